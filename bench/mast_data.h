#pragma once
/// The mast's mechanism as data, the "mast" section of the vehicle file (data-format.md 2.9b
/// and 2.9c): the tilt cylinders, the lateral compliance, the duplex lift with its cylinders,
/// chains, end stops and guide rollers. Plain structs filled by bench/mast_spec.cpp and
/// bench/mast_lift_spec.cpp; part of VehicleSpec (vehicle_spec.h).
#include "bench/held_cylinder_law.h"
#include "bench/mass_properties.h"
#include "bench/valve_flow.h"

#include <array>
#include <string>
#include <vector>

namespace forkbench {

/// The mast's mechanism ("mast" in the vehicle file, data-format.md 2.9b). Rigid: the mast
/// body hangs on its joint as the joints list says (the study's strapped mast). Tilting: that
/// joint is a pin about y at the pivot, held by the tilt cylinders between the joint's
/// parent (the chassis) and the mast, their valve closed on the static load.
enum class MastModel { Rigid, Tilting };

struct TiltCylinderSpec {
    std::string name;                   ///< its loads.csv prefix, e.g. "tilt_L"
    Vec3d parent_point_m{0, 0, 0};      ///< on the mast joint's parent, vehicle frame
    Vec3d mast_point_m{0, 0, 0};        ///< on the mast body, vehicle frame
};

/// The lift of a duplex or triplex mast ("mast.lift", data-format.md 2.9c), every slide along
/// the mast's axis (z of the mast body, vertical at the design position). Duplex: the inner
/// stage slides in the mast, pushed by the lift cylinders from the mast's foot; the carriage
/// slides in the inner stage, hung on chains anchored to the mast and passed over sheaves at
/// the inner stage's top, so it rises twice as fast as the stage (2:1). Triplex: a middle
/// stage slides in the mast, pushed by the cylinders; the inner stage slides in the middle
/// one, hung on chains from the mast over the middle stage's sheaves; the carriage hangs on
/// chains from the middle stage over the inner stage's: each slide moves in its guide as far
/// as the one below it, the carriage rises three times as fast as the middle stage (3:1).
/// "fixed": the stages and carriage stay welded as the joints list gives them (the study's
/// strapped mast). A lift cycle test always runs the lift.
enum class LiftModel { Fixed, Duplex, Triplex };

/// A lift cylinder from the mast's foot to the inner stage's crosshead.
struct LiftCylinderSpec {
    std::string name;                   ///< its loads.csv prefix, e.g. "lift_L"
    Vec3d base_point_m{0, 0, 0};        ///< on the mast, vehicle frame, design position
    Vec3d rod_point_m{0, 0, 0};         ///< on the inner stage
};

/// A lift chain: from its anchor on the sheave's guide (the mast; a triplex's carriage chains:
/// the middle stage) up over the sheave on the stage that slides in it and down to the body
/// that slides in that stage (the carriage; a triplex's stage chains: the inner stage); two
/// straight strands, a unilateral elastic tie (it never pushes).
struct LiftChainSpec {
    std::string name;                   ///< its loads.csv prefix, e.g. "chain_L"
    Vec3d anchor_m{0, 0, 0};
    Vec3d sheave_m{0, 0, 0};            ///< where both strands leave the sheave
    Vec3d end_m{0, 0, 0};               ///< on the hung body
};

/// The end stops of a slide: an IMPACT buffer, F = K d^e + Cmax step(d, 0, 0, dmax, 1) dd/dt,
/// d the overtravel beyond the slide's end.
struct EndStopSpec {
    double stiffness_N_per_m_pow = 0;
    double exponent = 1;
    double damping_max_N_s_per_m = 0;
    double full_damping_depth_m = 0;
};

/// A guide roller pair of a slide, at height z_m (vehicle frame, design position) on the
/// sliding body (it moves with it) or on the body it slides in (fixed there).
struct GuideRollerSpec {
    double z_m = 0;
    bool onSlidingBody = true;
};

/// Friction of a slide's guide rollers (their rolling resistance, bearings and side pads as
/// one smooth Coulomb law): F = -mu N tanh(v / v_reg) along the slide, N the sum of the roller
/// pairs' loads across it (fore-aft and lateral, each pair's magnitude). N follows the slide's
/// reaction through a first-order lag of normal_load_lag_s: the reaction needs the
/// accelerations, which need the friction, and the lag cuts that loop.
struct RollerFrictionSpec {
    double coefficient = 0;                  ///< mu; 0: no friction
    double regularisation_speed_mps = 0.005; ///< v_reg
    double normal_load_lag_s = 0.002;
    bool present() const { return coefficient > 0; }
};

/// A triplex's middle stage ("mast.lift.middle_stage"): its slide in the mast, guide rollers
/// and the chains the inner stage hangs on.
struct MiddleStageSpec {
    std::string body;
    double bottom_m = 0, travel_m = 0;  ///< its slide's ends, as the stage's
    std::array<GuideRollerSpec, 2> rollers;
    std::vector<LiftChainSpec> chains;  ///< from the mast over its sheaves to the inner stage
};

struct MastLiftSpec {
    bool present = false;               ///< the vehicle file describes a lift
    LiftModel model = LiftModel::Fixed;
    /// The layout the file describes: a middle stage makes it a triplex (the model a test
    /// runs it with).
    LiftModel layout = LiftModel::Duplex;
    MiddleStageSpec middle;             ///< a triplex's
    std::string stage = "inner_mast";   ///< the inner stage's body
    std::string carriage = "carriage";
    /// The slides' ends, from the design positions: the stage's in the mast and the
    /// carriage's in the stage (bottom <= 0 <= travel); the end stops act beyond them.
    double stage_bottom_m = 0, stage_travel_m = 0;
    double carriage_bottom_m = 0, carriage_travel_m = 0;
    std::vector<LiftCylinderSpec> cylinders;  ///< from the mast to the driven stage
    HydraulicCylinderSpec cylinder;     ///< every lift cylinder's; valve figures per cylinder
    std::vector<LiftChainSpec> chains;  ///< the carriage's
    double chain_axial_stiffness_N = 0; ///< EA of one chain
    double chain_damping_N_s_per_m = 0;
    EndStopSpec end_stop;               ///< every slide end's
    std::array<GuideRollerSpec, 2> stage_rollers, carriage_rollers;
    RollerFrictionSpec roller_friction;  ///< both slides'; absent in the file: none
    /// Set by the test, not the vehicle file: the carriage's lift above its design position
    /// at the start, and the valve command in simulation time.
    double start_height_m = 0;
    ValveCommand valve;

    bool runs() const { return present && model != LiftModel::Fixed; }
    bool triplex() const { return layout == LiftModel::Triplex; }
    /// The stage the cylinders push: the middle one of a triplex, else the inner one.
    const std::string& driven() const { return triplex() ? middle.body : stage; }
    /// The body the inner stage slides in (a triplex's middle stage, else the mast body
    /// `mast`): its rollers' guide and the carriage chains' anchor.
    const std::string& stageGuide(const std::string& mast) const { return triplex() ? middle.body : mast; }
    /// The carriage's rise per unit of the driven stage's: 2 (duplex), 3 (triplex).
    double liftRatio() const { return triplex() ? 3.0 : 2.0; }
    /// How far the carriage can rise: each slide moves as far as the driven one.
    double reach_m() const;
};

/// A tilting mast's lateral compliance: the mast's bending and torsion sideways and its pivot
/// bearings lumped into a rotational spring and damper about the fore-aft (x) axis through
/// the pivot, the mast then swaying on it and on its two tilt cylinders (pushed one against
/// the other).
struct MastLateralSpec {
    double stiffness_N_m_per_rad = 0;  ///< 0: the pivot pins hold the mast upright
    double damping_N_m_s_per_rad = 0;
    bool present() const { return stiffness_N_m_per_rad > 0; }
};

struct MastSpec {
    MastModel model = MastModel::Rigid;
    std::string body = "mast";
    Vec3d pivot_m{0, 0, 0};
    std::vector<TiltCylinderSpec> tilt_cylinders;
    HeldCylinderSpec cylinder;          ///< every tilt cylinder's
    MastLateralSpec lateral;            ///< used by a tilting mast; the rigid one stays welded
    MastLiftSpec lift;
    /// A tilting mast with a lateral compliance: its joint sways about x, then tilts about y.
    bool sways() const { return model == MastModel::Tilting && lateral.present(); }
    /// The tilt angle's coordinate in the mast joint (after the sway's, when it sways).
    int tiltCoordinate() const { return sways() ? 1 : 0; }
};

}  // namespace forkbench

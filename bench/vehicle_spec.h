#pragma once
/// The vehicle as data: plain structs filled by the one validating reader of
/// `data/vehicles/<truck>/vehicle.json`. All positions are in the vehicle frame at the
/// design position (x forward, y left, z up; origin on the ground below the front-axle
/// centre; tyres undeformed and touching the ground). SI units; JSON keys carry them.
#include "bench/mass_properties.h"
#include "bench/mast_data.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

struct BodySpec {
    std::string name;
    /// COM and inertia in the vehicle frame: the parts combined (or `explicit_mass`), then
    /// the inertia scales applied (assembleBodyMass, mass_balance.h).
    MassProperties mass;
    std::vector<SolidPart> parts;       ///< the solids it was built from (may be empty)
    /// Factors on the central roll (Ixx) and pitch (Iyy) inertia after assembly, realised by
    /// stretching the mass distribution laterally (fore-aft): mass_balance.h. 1: none.
    double Ixx_scale = 1;
    double Iyy_scale = 1;
    /// A body without parts: its mass properties as the file gives them, before the scales.
    MassProperties explicit_mass;
};

/// A part of a body, "<body>/<part>" in the vehicle file.
struct PartRef {
    std::string body;
    std::string part;
};

/// The weighed figures a vehicle's masses must reproduce, and the two parts whose masses are
/// solved to do it (bench/mass_balance.h; "mass_balance" in the vehicle file).
struct MassBalanceSpec {
    double total_mass_kg = 0;
    /// From weighed axle loads (front, rear) or else a documented COM x.
    bool from_axle_loads = true;
    double front_axle_kg = 0;
    double rear_axle_kg = 0;
    double com_x_m = 0;                 ///< when !from_axle_loads
    std::array<PartRef, 2> solved_parts;
};

/// A joint's mobilizer, by its name in the vehicle file: "free" (6 dof), "weld" (0),
/// "pin" (1, about `axis`), "translation" (3), "slider" (1, along `axis`).
/// Universal: a rotation about the joint frame's x axis, then about the new y (a tilting mast
/// that also sways sideways); its coordinates in that order.
enum class JointType { Free, Weld, Pin, Translation, Slider, Universal };
std::string toString(JointType type);

/// A mobilizer between two bodies. Frames: both sides at `location_m`, aligned with the
/// vehicle frame (a pin's or slider's axis is `axis`).
struct JointSpec {
    std::string name;
    JointType type = JointType::Weld;   ///< the file always names it
    std::string parent;                 ///< "ground" or a body
    std::string child;
    Vec3d location_m{0, 0, 0};
    Vec3d axis{0, 0, 1};
    /// Name of the reaction-load channels on the parent (chassis-frame force on the
    /// parent), e.g. "pivot_rear", "mast", "battery"; empty for none.
    std::string load_name;
};

/// A bushing's law, by its name in the vehicle file. "linear" is the study's Table 3 law;
/// the others add one physical effect each (bushing.h): "dead_band" (play: no force inside
/// +-gap), "progressive" (stiffening elastomer), "support" (compression-only along z,
/// friction and play in x-y: a body resting on a flange).
enum class BushingLawType { Linear, DeadBand, Progressive, Support };
std::string toString(BushingLawType law);

/// Parameters of a 6-dof bushing.
struct BushingLawSpec {
    BushingLawType law = BushingLawType::Linear;
    Vec3d stiffness_translation_N_per_m{0, 0, 0};
    Vec3d damping_translation_N_s_per_m{0, 0, 0};
    Vec3d stiffness_rotation_N_m_per_rad{0, 0, 0};
    Vec3d damping_rotation_N_m_s_per_rad{0, 0, 0};
    Vec3d gap_translation_m{0, 0, 0};          ///< dead_band, support (x, y)
    Vec3d gap_rotation_rad{0, 0, 0};           ///< dead_band
    double progressive_reference_m = 0;        ///< progressive: k(d) = k (1 + (d/d_ref)^2)
    double friction_mu = 0;                    ///< support: sliding friction on the flange
    double friction_velocity_mps = 0.01;       ///< support: regularisation of the friction
    /// support: a strap pulls the child onto its stop with this constant force (0: it
    /// rests by its weight alone). It lifts off only once its inertia needs more than
    /// weight + preload, and is pulled back with the preload while lifted.
    double support_preload_N = 0;
};

/// A force element between a frame on `parent` and one on `child`, both at `location_m`
/// aligned with the vehicle frame at the design position.
struct BushingSpec {
    std::string name;
    std::string parent;
    std::string child;
    Vec3d location_m{0, 0, 0};
    BushingLawSpec law;
    std::string load_name;              ///< force on the parent, parent frame (e.g. "mount_FL")
    std::string child_frame_load_name;  ///< same force in the child frame (e.g. "hub_FL")
};

/// TMeasy vertical tyre law Fz = a1 dz + a2 dz^2 + d ddz/dt (bench/tmeasy_vertical.h).
struct TmeasyVerticalSpec {
    double a1_N_per_m = 0;
    double a2_N_per_m2 = 0;
    double damping_N_s_per_m = 0;
};

/// LuGre bristle parameters, normalised by the normal load (bench/lugre_friction.h).
struct LugreFrictionSpec {
    double sigma0_per_m = 0;            ///< bristle stiffness per unit load [1/m]
    double sigma1_s_per_m = 0;          ///< bristle damping per unit load [s/m]
    double sigma2_s_per_m = 0;          ///< viscous friction per unit load [s/m]
    double stribeck_velocity_mps = 0;   ///< v_s of the Stribeck curve
    double stribeck_exponent = 0.5;     ///< delta: exp(-|v/v_s|^delta) (0.5 as the forklift study)
};

/// TMeasy's longitudinal force-slip characteristic (Rill, TMeasy) at two loads, the payload
/// Fz_N and twice it, with the tread's first-order dynamics (bench/tmeasy_longitudinal.h).
/// Index 0: at Fz_N, index 1: at 2 Fz_N.
struct TmeasyLongitudinalSpec {
    double payload_N = 0;                  ///< Fz_N
    double initial_slope_N[2] = {0, 0};    ///< dF0: dF/ds at s = 0 [N per unit slip]
    double max_force_N[2] = {0, 0};        ///< F_M, reached at s_M
    double max_slip[2] = {0, 0};           ///< s_M
    double sliding_force_N[2] = {0, 0};    ///< F_S, from s_S on
    double sliding_slip[2] = {0, 0};       ///< s_S
    double stiffness_N_per_m = 0;          ///< c_x: the tread's longitudinal stiffness
    double damping_N_s_per_m = 0;          ///< d_x: its damping
    double numerical_velocity_mps = 0.01;  ///< v_N: regularises the slip near standstill
};

/// A contact's normal law, by its name in the vehicle file: "impact" (the study's law,
/// ContactLawSpec's K, m, Cmax, dmax) or "tmeasy" (`tmeasy`; K, m, dmax unused).
enum class NormalLaw { Impact, Tmeasy };
std::string toString(NormalLaw law);

/// A contact's friction law, by its name in the vehicle file: "coulomb" (Adams' smooth
/// Coulomb curve: ContactLawSpec's v_s, v_d), "lugre" (`lugre`) or "tmeasy" (TMeasy's
/// longitudinal characteristic with tread dynamics, `tmeasy_longitudinal`; the side
/// slip on the smooth Coulomb curve).
enum class FrictionLaw { Coulomb, Lugre, Tmeasy };
std::string toString(FrictionLaw law);

/// The normal law (IMPACT or TMeasy) and the friction law (smooth Coulomb or LuGre) of
/// one contact function.
struct ContactLawSpec {
    NormalLaw normal_law = NormalLaw::Impact;
    TmeasyVerticalSpec tmeasy;
    double stiffness_N_per_m_pow = 0;   ///< K [N/m^m]
    double exponent = 1.5;              ///< m
    double damping_max_N_s_per_m = 0;   ///< Cmax
    double full_damping_depth_m = 0;    ///< dmax: penetration of full damping
    double mu_static = 0;
    double mu_dynamic = 0;
    FrictionLaw friction_law = FrictionLaw::Coulomb;
    double stiction_velocity_mps = 0;   ///< v_s
    double friction_velocity_mps = 0;   ///< v_d
    LugreFrictionSpec lugre;
    TmeasyLongitudinalSpec tmeasy_longitudinal;
};

struct AxleContactSpec {
    ContactLawSpec ground;
    ContactLawSpec obstacle;
};

struct TyreSpec {
    std::string name;                   ///< e.g. "FL1"
    double lateral_offset_m = 0;        ///< along the spin axis from the wheel centre
    double radius_m = 0;
    double width_m = 0;
};

struct WheelStationSpec {
    std::string name;                   ///< "FL", "FR", "RL", "RR" (or "R" on a 3-wheeler)
    std::string axle;                   ///< key into VehicleSpec::contacts
    std::string hub_body;
    std::string wheel_body;
    std::string spin_joint;             ///< the pin between hub and wheel
    std::string bushing;                ///< the hub bushing that carries the station
    bool driven = false;
    std::vector<TyreSpec> tyres;
};

struct SensorSpec {
    std::string name;                   ///< "FL", ..., "CH", "SE"
    std::string body;
    Vec3d location_m{0, 0, 0};
    /// The accelerometer's measuring axes (its _ax and _az channels) in vehicle axes at rest:
    /// unit vectors, at right angles; by default the truck's x (forward) and z (up). A sensor
    /// mounted tilted on its body reads along its own axes.
    Vec3d x_axis{1, 0, 0}, z_axis{0, 0, 1};
};

/// How the driven wheels are driven, by the name in the vehicle file: "speed_controller"
/// (a wheel torque from a speed loop, drive_torque.h) or "prescribed_spin" (the spin
/// itself prescribed, drive_motion.h).
enum class DriveControl { SpeedController, PrescribedSpin };
std::string toString(DriveControl control);

/// How the dynamic run begins, by the name in the vehicle file: "rest" (the study's run-up:
/// from standstill along the ramp law) or "rolling" (at the ramp's end, already at speed,
/// from the static equilibrium carried forward: rolling_start.h).
enum class DriveStart { Rest, Rolling };
std::string toString(DriveStart start);

/// Run-up before the record: driven wheels follow v(t) = V (3 s^2 - 2 s^3), s = t/ramp,
/// then the speed is held for `settle_s` so transients decay. A rolling start skips the
/// ramp (the record still starts at ramp_s + settle_s).
struct DriveSpec {
    double ramp_s = 2.0;
    double settle_s = 0.5;
    DriveStart start = DriveStart::Rolling;
    DriveControl control = DriveControl::SpeedController;
    double speed_bandwidth_hz = 1.0;    ///< speed loop bandwidth of the speed controller
    /// Wheel-angle hold of the speed controller between hub and wheel, per driven wheel
    /// [N m/rad]; 0: none, the speed loop alone (drive_torque.h).
    double torsional_stiffness_N_m_per_rad = 0.0;
};

/// The service brakes (optional; a braking test needs them): a torque between hub and
/// wheel on every station of `axle`, up to `max_torque_N_m` each at full demand, opposing
/// the wheel's spin through tanh(omega / lock_speed_rad_s): a disc brake's dry friction,
/// smoothed below the lock speed so a locked wheel is a stiff damper, not a switch.
struct BrakeSpec {
    std::string axle;                  ///< empty: the vehicle has no brakes
    double max_torque_N_m = 0;
    double lock_speed_rad_s = 0.2;
};

struct SolverSpec {
    std::string integrator = "cpodes";  ///< "cpodes" (implicit BDF), "rkmerson", "rk3"
    double accuracy = 1e-3;
    /// Upper bound on the step: the integrator must not stride over the obstacle.
    double max_step_s = 2e-3;
};

/// One switched-on model extension and its parameter values (bench/extensions/).
struct ExtensionSetting {
    std::string id;
    std::map<std::string, double> values;
};

/// How the road reaches the tyres, by the name in the vehicle file (and --excitation).
/// "contact": tyres meet ground and obstacle through unilateral contacts (they can lift
/// off). "imposed": the road profile under each tyre centre is imposed through a bilateral
/// spring-damper linearised at the static load (no lift-off possible), the classic
/// displacement-driven rig model.
enum class Excitation { Contact, Imposed };
std::string toString(Excitation excitation);
/// @throws InputError for a name that is no excitation.
Excitation parseExcitation(const std::string& name);

struct VehicleSpec {
    std::string name;
    std::string file;                   ///< the entry file it was read from
    double gravity_mps2 = 9.81;
    std::vector<BodySpec> bodies;
    /// Held total mass and COM x (none: the parts' masses are taken as given).
    std::optional<MassBalanceSpec> mass_balance;
    std::vector<JointSpec> joints;
    std::vector<BushingSpec> bushings;
    std::vector<WheelStationSpec> stations;
    std::map<std::string, AxleContactSpec> contacts;
    std::vector<SensorSpec> sensors;
    DriveSpec drive;
    BrakeSpec brakes;
    MastSpec mast;
    SolverSpec solver;
    Excitation excitation = Excitation::Contact;
    /// Rounding radius of the obstacle's edges (0: sharp trapezoid) [m].
    double obstacle_edge_radius_m = 0;
    /// Extensions applied to this spec, in order (for vehicle.extended.json and reports).
    std::vector<ExtensionSetting> extensions;

    const BodySpec& body(const std::string& name) const;
    BodySpec& updBody(const std::string& name);
    const BushingSpec& bushing(const std::string& name) const;
    BushingSpec& updBushing(const std::string& name);
    const JointSpec& joint(const std::string& name) const;
    double totalMass_kg() const;
    /// Static normal load per tyre of a station estimated from the mass distribution
    /// (axle shares from the COM's x position, shared evenly by the axle's tyres) [N].
    double estimateStaticTyreLoad_N(const WheelStationSpec& station) const;
    /// Distance between the mean x of the front-axle and of the rear-axle wheel
    /// centres (stations with axle "front" and "rear") [m].
    double wheelbase_m() const;
    /// Wheel centre of a station in the vehicle frame (its spin joint's location).
    Vec3d wheelCentre_m(const WheelStationSpec& station) const;
};

/// Reads and validates a vehicle file. A top-level section given as a string names a
/// subsystem file beside the entry file holding that section. Unknown keys, missing
/// fields, non-physical values and dangling references throw InputError naming the
/// file, the field and the value.
VehicleSpec readVehicleSpec(const std::string& path);

/// The same from the JSON text of the entry file `path` (named in messages; subsystem files
/// and meshes are still looked up beside it).
VehicleSpec readVehicleSpecText(const std::string& text, const std::string& path);

/// Throws InputError if the spec is inconsistent (duplicate names, unknown bodies,
/// topology not a tree rooted at ground, ...). Called by readVehicleSpec; public so that
/// code which edits a spec (calibration, extensions) can re-check it.
void validateVehicleSpec(const VehicleSpec& spec);

}  // namespace forkbench

#pragma once
/// A single-acting hydraulic cylinder between two bodies (a mast's lift cylinder; held, a
/// tilt cylinder's column): the oil column's pressure p is a state of the model,
///   dp/dt = beta / V(x) (Q - A dx/dt),   V(x) = V_0 + A x,
/// x the extension beyond the retracted length (the distance between the attachment points
/// less L_0), A the piston area, beta the effective bulk modulus (oil, hoses, entrained air)
/// and V_0 the dead volume at x = 0. The cylinder pushes its ends apart with
///   F = A p - c dx/dt
/// (c the seals' viscous friction). The valve's flow follows an orifice law from the
/// command u in [-1, 1]:
///   u > 0 (lift):  Q = u Q_max sqrt(max(0, p_s - p) / dp_N)
///   u < 0 (lower): Q = u Q_max sqrt(max(0, p) / dp_N)          (to the tank at 0 gauge)
///   u = 0 (held):  Q = 0, a leak-free column
/// plus the relief valve, Q_r = -K_r (p - p_relief) above p_relief. Pressures are gauge;
/// the column cannot pull: below zero the rate is driven back up as by cavitation
/// (p >= 0 in effect, a smooth floor). Held, the column is a spring A^2 beta / V(x): a load m
/// on it rings at sqrt(A^2 beta / (V m)) / (2 pi).
#include "bench/attachment_line.h"
#include "bench/simbody.h"

#include <vector>

namespace forkbench {

struct HydraulicCylinderSpec {
    double piston_area_m2 = 0;          ///< A
    double bulk_modulus_Pa = 0;         ///< beta, effective
    double dead_volume_m3 = 0;          ///< V_0: oil at zero extension (hoses, valve block)
    double retracted_length_m = 0;      ///< L_0: attachment distance at zero extension
    double seal_damping_N_s_per_m = 0;  ///< c
    double valve_flow_m3_per_s = 0;     ///< Q_max at full command and the nominal drop
    double valve_nominal_drop_Pa = 0;   ///< dp_N
    double supply_pressure_Pa = 0;      ///< p_s (pump, gauge)
    double relief_pressure_Pa = 0;      ///< p_relief (gauge)
    double relief_gain_m3_per_s_Pa = 0; ///< K_r
};

/// A valve command history: linear between the points, held after the last, 0 before the
/// first.
struct ValveCommand {
    std::vector<double> time_s, command;  ///< command in [-1, 1]
    double at(double t) const;
};

/// The valve's flow into the column at pressure p and command u [m^3/s] (relief included).
double calcValveFlow(const HydraulicCylinderSpec& spec, double command, double pressure_Pa);

class HydraulicCylinder : public SimTK::Force::Custom::Implementation {
public:
    /// Between station `s1_B` on body 1 and `s2_B` on body 2; the initial pressure is set
    /// in the state (setPressure), e.g. the static value m g / A.
    HydraulicCylinder(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body1,
                      const SimTK::Vec3& s1_B, const SimTK::MobilizedBody& body2, const SimTK::Vec3& s2_B,
                      HydraulicCylinderSpec spec, ValveCommand command);

    void setPressure(SimTK::State& state, double pressure_Pa) const;
    double getPressure(const SimTK::State& state) const;
    /// The push A p - c dx/dt on the ends [N].
    double calcForce(const SimTK::State& state) const;
    const HydraulicCylinderSpec& spec() const { return spec_; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// dp/dt.
    void realizeDynamics(const SimTK::State& state) const override;

private:
    AttachmentLine calcLine(const SimTK::State& state) const;
    double calcPush(const SimTK::State& state, const AttachmentLine& line) const;

    SimTK::SubsystemIndex subsystem_;
    const SimTK::MobilizedBody& body1_;
    const SimTK::MobilizedBody& body2_;
    SimTK::Vec3 s1_B_, s2_B_;
    HydraulicCylinderSpec spec_;
    ValveCommand command_;
    mutable SimTK::ZIndex pressureIndex_;
};

}  // namespace forkbench

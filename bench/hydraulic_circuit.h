#pragma once
/// Single-acting hydraulic cylinders on one hose (a mast's lift cylinders, teed to one
/// valve): one oil column, one pressure. Its state is the oil the circuit holds, m, counted as
/// the volume that oil takes at zero gauge pressure; the pressure follows from the chambers'
/// volume by the exact law of a fluid of constant bulk modulus beta,
///   p = beta ln(m / V),   V = sum_i (V_0 + A x_i),
/// x_i each cylinder's extension beyond its retracted length (the distance between its
/// attachment points less L_0), A the piston area and V_0 each cylinder's dead volume at
/// x = 0 (hoses, valve block). The valve's flow Q (at the circuit's pressure) changes the
/// content by
///   dm/dt = Q max(1, m / V)
/// so that dp/dt = beta / V (Q - A sum_i dx_i/dt), the usual column law. With the oil as the
/// state the pressure is a function of the positions, so a held column is a spring in the
/// static equilibrium and in the linearised modes (which perturb positions and velocities
/// only): held, a load m_eff on n cylinders rings at sqrt(n A^2 beta / (V_1 m_eff)) / (2 pi),
/// V_1 one cylinder's volume. Oil flows between the cylinders freely: they share the load by
/// the pressure, whatever their extensions. Each cylinder pushes its ends apart with
///   F_i = A max(p, 0) - c dx_i/dt
/// (c the seals' viscous friction): with less oil than the chambers' volume (m < V) they hold
/// a void at zero gauge, they cannot pull. The valve's figures are per cylinder (the vehicle
/// file's): the circuit's valve passes n times one cylinder's flow (valve_flow.h).
#include "bench/attachment_line.h"
#include "bench/simbody.h"
#include "bench/valve_flow.h"

#include <vector>

namespace forkbench {

/// A cylinder's attachments: station s1_B on body 1 (its base), s2_B on body 2 (its rod).
struct CylinderMount {
    const SimTK::MobilizedBody* body1 = nullptr;
    SimTK::Vec3 s1_B;
    const SimTK::MobilizedBody* body2 = nullptr;
    SimTK::Vec3 s2_B;
};

class HydraulicCircuit : public SimTK::Force::Custom::Implementation {
public:
    /// The oil it starts with is set in the state (setPressure), e.g. for the static
    /// pressure.
    HydraulicCircuit(const SimTK::GeneralForceSubsystem& forces, std::vector<CylinderMount> cylinders,
                     HydraulicCylinderSpec spec, ValveCommand command);

    /// Fills the circuit with the oil that makes pressure `pressure_Pa` at the state's
    /// extensions (realizes the state to Position).
    void setPressure(SimTK::State& state, double pressure_Pa) const;

    /// Cylinder `i`'s extension, its rate, the circuit's pressure, the cylinder's push and the
    /// circuit's valve flow. Needs Stage::Velocity.
    struct Reading {
        double extension_m = 0, rate_mps = 0;
        double pressure_Pa = 0;   ///< gauge, 0 while the chambers hold a void
        double force_N = 0;       ///< the push on the ends, seal damping included
        double flow_m3_per_s = 0; ///< into the circuit, relief included
    };
    Reading read(const SimTK::State& state, std::size_t cylinder) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// dm/dt.
    void realizeDynamics(const SimTK::State& state) const override;

private:
    /// One chamber's volume at the attachment distance `length_m`.
    double chamberVolume_m3(double length_m) const;
    /// The chambers' volume from the positions alone. Needs Stage::Position.
    double volume_m3(const SimTK::State& state) const;
    double pressure_Pa(const SimTK::State& state, double volume_m3) const;
    double valveFlow_m3_per_s(const SimTK::State& state, double pressure_Pa) const;

    SimTK::SubsystemIndex subsystem_;
    std::vector<CylinderMount> cylinders_;
    HydraulicCylinderSpec spec_;
    ValveCommand command_;
    mutable SimTK::ZIndex oilIndex_;
};

}  // namespace forkbench

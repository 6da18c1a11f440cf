#pragma once
/// A single-acting hydraulic cylinder between two bodies (a mast's lift cylinder). Its state
/// is the oil it holds, m, counted as the volume that oil takes at zero gauge pressure; the
/// pressure follows from the chamber volume by the exact law of a fluid of constant bulk
/// modulus beta,
///   p = beta ln(m / V(x)),   V(x) = V_0 + A x,
/// x the extension beyond the retracted length (the distance between the attachment points
/// less L_0), A the piston area and V_0 the dead volume at x = 0 (hoses, valve block). The
/// valve's flow Q (at the chamber's pressure) changes the content by
///   dm/dt = Q max(1, m / V)
/// so that dp/dt = beta / V (Q - A dx/dt), the usual column law. With the oil as the state
/// the pressure is a function of the positions, so a held column is a spring in the static
/// equilibrium and in the linearised modes (which perturb positions and velocities only):
/// held, a load m_eff on it rings at sqrt(A^2 beta / (V m_eff)) / (2 pi).
/// The cylinder pushes its ends apart with
///   F = A max(p, 0) - c dx/dt
/// (c the seals' viscous friction): with less oil than the chamber's volume (m < V) the
/// chamber holds a void at zero gauge, it cannot pull. The valve's flow Q: valve_flow.h.
#include "bench/attachment_line.h"
#include "bench/simbody.h"
#include "bench/valve_flow.h"

namespace forkbench {

class HydraulicCylinder : public SimTK::Force::Custom::Implementation {
public:
    /// Between station `s1_B` on body 1 and `s2_B` on body 2; the oil it starts with is set
    /// in the state (setPressure), e.g. for the static pressure m g / A.
    HydraulicCylinder(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body1,
                      const SimTK::Vec3& s1_B, const SimTK::MobilizedBody& body2, const SimTK::Vec3& s2_B,
                      HydraulicCylinderSpec spec, ValveCommand command);

    /// Fills the column with the oil that makes pressure `pressure_Pa` at the state's
    /// extension (realizes the state to Position).
    void setPressure(SimTK::State& state, double pressure_Pa) const;

    /// Extension, its rate, the pressure, the push and the valve's flow. Needs
    /// Stage::Velocity.
    struct Reading {
        double extension_m = 0, rate_mps = 0;
        double pressure_Pa = 0;   ///< gauge, 0 while the chamber holds a void
        double force_N = 0;       ///< the push on the ends, seal damping included
        double flow_m3_per_s = 0; ///< into the chamber, relief included
    };
    Reading read(const SimTK::State& state) const;
    const HydraulicCylinderSpec& spec() const { return spec_; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// dm/dt.
    void realizeDynamics(const SimTK::State& state) const override;

private:
    Reading readAlong(const SimTK::State& state, const AttachmentLine& line) const;
    double chamberVolume_m3(double extension_m) const;
    /// The extension from the positions alone. Needs Stage::Position.
    double extension_m(const SimTK::State& state) const;

    SimTK::SubsystemIndex subsystem_;
    const SimTK::MobilizedBody& body1_;
    const SimTK::MobilizedBody& body2_;
    SimTK::Vec3 s1_B_, s2_B_;
    HydraulicCylinderSpec spec_;
    ValveCommand command_;
    mutable SimTK::ZIndex oilIndex_;
};

}  // namespace forkbench

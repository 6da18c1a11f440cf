#pragma once
/// The guide rollers' friction on one slide of a running lift (a mast stage's or the
/// carriage's), as a mobility force along the slide:
///   F = -mu N_lag tanh(v / v_reg),   dN_lag/dt = (N - N_lag) / tau,
/// with N the sum of the roller pairs' loads across the slide (guide_rollers.h) and v the
/// slide's speed. N is the Slider mobilizer's reaction, known only once the accelerations
/// are, and the accelerations depend on the friction: the lag tau (short against the lift's
/// own dynamics, the column's period) cuts that algebraic loop, and N_lag is a state. The
/// work the friction dissipates, integral of -F v, is another, for the energy balance.
/// At standstill the smooth law gives no force: a held load rests on its oil column.
#include "bench/guide_rollers.h"
#include "bench/simbody.h"
#include "bench/vehicle_spec.h"

#include <array>

namespace forkbench {

class RollerFriction : public SimTK::Force::Custom::Implementation {
public:
    /// On `slide` (a Slider mobilizer) whose joint sits at `jointZ_m` (vehicle frame, design
    /// position), guided by `rollers`.
    RollerFriction(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& slide, double jointZ_m,
                   const std::array<GuideRollerSpec, 2>& rollers, RollerFrictionSpec law);

    struct Reading {
        double normal_N = 0;       ///< N_lag, the load the friction acts with
        double force_N = 0;        ///< along the slide's axis on the sliding body
        double dissipated_J = 0;   ///< since the start
    };
    /// Needs Stage::Velocity.
    Reading read(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// dW/dt = -F v.
    void realizeDynamics(const SimTK::State& state) const override;
    /// dN_lag/dt from the slide's reaction, which needs the accelerations.
    void realizeAcceleration(const SimTK::State& state) const override;

private:
    double calcForce_N(const SimTK::State& state) const;

    SimTK::SubsystemIndex subsystem_;
    const SimTK::MobilizedBody& slide_;
    double jointZ_m_;
    std::array<GuideRollerSpec, 2> rollers_;
    RollerFrictionSpec law_;
    mutable SimTK::ZIndex normalIndex_, workIndex_;
};

}  // namespace forkbench

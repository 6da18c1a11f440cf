#pragma once
/// The service brakes as a torque between hub and wheel on each braked wheel:
///   T = -demand T_max h(t) tanh(omega / omega_lock),  h = smooth step from 0 at t_on to 1
///   at t_on + t_rise (3 s^2 - 2 s^3),
/// omega the wheel's spin relative to its hub. Above the lock speed it is a disc brake's
/// dry friction torque; below it the torque falls smoothly to zero with the spin, so a
/// locked wheel is a stiff damper (T_max / omega_lock) instead of a switch the integrator
/// would have to find. Its reaction loads the hub, so the hub loads carry the brake torque.
/// The application (t_on, demand, t_rise) lives in the state (Instance stage): one built
/// system serves every test; until it is set the brakes are off.
#include "bench/simbody.h"
#include "bench/vehicle_spec.h"

#include <vector>

namespace forkbench {

class BrakeTorque : public SimTK::Force::Custom::Implementation {
public:
    BrakeTorque(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                std::vector<SimTK::MobilizedBodyIndex> wheels, const BrakeSpec& spec);

    /// Brakes on from `start_s` (simulation time), rising to `demand` in (0, 1] of the full
    /// torque over `rise_s`.
    void setApplication(SimTK::State& state, double start_s, double demand, double rise_s) const;
    /// The torque on a braked wheel about its spin joint [N m].
    double calcTorque(const SimTK::State& state, SimTK::MobilizedBodyIndex wheel) const;
    const std::vector<SimTK::MobilizedBodyIndex>& wheels() const { return wheels_; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;

private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    SimTK::SubsystemIndex subsystem_;
    std::vector<SimTK::MobilizedBodyIndex> wheels_;
    BrakeSpec spec_;
    mutable SimTK::DiscreteVariableIndex startIndex_, demandIndex_, riseIndex_;
};

}  // namespace forkbench

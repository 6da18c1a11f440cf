#pragma once
/// The drive as a speed controller: each driven wheel gets a torque from its hub
///   T = J_eq domega_ref/dt + c (omega_ref(t) - omega),  J_eq = (M / n) r^2,  c = 2 pi f_bw J_eq
/// with omega_ref = v(t) / r from the cubic run-up law (drive_motion.h), M the truck's mass,
/// n the number of driven wheels, r the loaded rolling radius and f_bw the speed loop's
/// bandwidth. The feed-forward term carries the run-up; the feedback holds the truck's
/// speed. Unlike a prescribed spin, the wheel can still roll with the body's pitch
/// oscillation: with the steep friction slope near zero slip, an imposed spin pins the
/// contact longitudinally and lowers the pitch frequency (about 12 % on the Traigo 80).
///
/// An optional torsional stiffness k adds T_k = -k (theta - theta_ref(t)) between hub and
/// wheel, theta the wheel's spin angle and theta_ref = x(t) / r the run-up law's distance
/// over the rolling radius: the angle hold of a PI speed loop's integral action or of a
/// stiff drive train behind a held motor. Without it (k = 0) the wheel angle has no
/// restoring force, only its speed has a damper.
#include "bench/drive_motion.h"
#include "bench/simbody.h"

#include <vector>

namespace forkbench {

class DriveTorque : public SimTK::Force::Custom::Implementation {
public:
    DriveTorque(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                std::vector<SimTK::MobilizedBodyIndex> wheels, double vehicleMass_kg, double ramp_s,
                double bandwidth_hz, double torsionalStiffness_N_m_per_rad = 0.0);

    void setTarget(SimTK::State& state, double speed_mps, double rollingRadius_m) const;
    /// From `time_s` on the drive gives no torque (the driver has left the accelerator).
    void setRelease(SimTK::State& state, double time_s) const;
    /// The torque on each driven wheel [N m].
    double calcTorque(const SimTK::State& state, SimTK::MobilizedBodyIndex wheel) const;
    /// Whether the wheel angle is held (k > 0): the spin angle then has a restoring force.
    bool holdsAngle() const { return torsionalStiffness_ > 0; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;

private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    SimTK::SubsystemIndex subsystem_;
    std::vector<SimTK::MobilizedBodyIndex> wheels_;
    double massPerWheel_kg_;
    double ramp_s_;
    double bandwidth_hz_;
    double torsionalStiffness_;
    mutable SimTK::DiscreteVariableIndex speedIndex_, radiusIndex_, releaseIndex_;
};

}  // namespace forkbench

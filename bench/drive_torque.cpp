#include "bench/drive_torque.h"

namespace forkbench {

using namespace SimTK;

DriveTorque::DriveTorque(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                         std::vector<MobilizedBodyIndex> wheels, double vehicleMass_kg, double ramp_s,
                         double bandwidth_hz, double torsionalStiffness_N_m_per_rad)
    : matter_(matter), subsystem_(forces.getMySubsystemIndex()), wheels_(std::move(wheels)),
      massPerWheel_kg_(vehicleMass_kg / std::max<std::size_t>(1, wheels_.size())), ramp_s_(ramp_s),
      bandwidth_hz_(bandwidth_hz), torsionalStiffness_(torsionalStiffness_N_m_per_rad) {}

void DriveTorque::realizeTopology(State& state) const {
    speedIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(0.0));
    radiusIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(1.0));
    releaseIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(Infinity));
}

void DriveTorque::setRelease(State& state, double time) const {
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, releaseIndex_)) = time;
}

void DriveTorque::setTarget(State& state, double speed, double radius) const {
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, speedIndex_)) = speed;
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, radiusIndex_)) = radius;
}

double DriveTorque::calcTorque(const State& state, MobilizedBodyIndex wheel) const {
    const double r = Value<Real>::downcast(state.getDiscreteVariable(subsystem_, radiusIndex_));
    const DriveLaw law{Value<Real>::downcast(state.getDiscreteVariable(subsystem_, speedIndex_)), ramp_s_};
    const double t = state.getTime();
    if (t >= Value<Real>::downcast(state.getDiscreteVariable(subsystem_, releaseIndex_))) return 0.0;
    const double J = massPerWheel_kg_ * r * r;
    const double c = 2 * Pi * bandwidth_hz_ * J;
    const MobilizedBody& body = matter_.getMobilizedBody(wheel);
    const double omega = body.getOneU(state, MobilizerUIndex(0));
    const double torque = J * law.accelerationAt(t) / r + c * (law.speedAt(t) / r - omega);
    // Skipped, not multiplied by zero, so k = 0 gives the speed loop's torque bit for bit.
    if (!holdsAngle()) return torque;
    const double theta = body.getOneQ(state, MobilizerQIndex(0));
    return torque - torsionalStiffness_ * (theta - law.distanceAt(t) / r);
}

void DriveTorque::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
    for (MobilizedBodyIndex w : wheels_)
        matter_.getMobilizedBody(w).applyOneMobilityForce(state, MobilizerUIndex(0), calcTorque(state, w), mobilityForces);
}

}  // namespace forkbench

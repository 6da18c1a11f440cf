#include "bench/drive_motion.h"

#include <algorithm>

namespace forkbench {

using namespace SimTK;

double DriveLaw::speedAt(double t) const {
    const double s = std::clamp(t / ramp_s, 0.0, 1.0);
    return speed_mps * s * s * (3.0 - 2.0 * s);
}

double DriveLaw::accelerationAt(double t) const {
    if (t <= 0 || t >= ramp_s) return 0.0;
    const double s = t / ramp_s;
    return speed_mps * 6.0 * s * (1.0 - s) / ramp_s;
}

double DriveLaw::distanceAt(double t) const {
    if (t <= 0) return 0.0;
    // V T (s^3 - s^4 / 2) during the ramp: V T / 2 at its end, then V per second.
    if (t >= ramp_s) return speed_mps * (ramp_s / 2 + (t - ramp_s));
    const double s = t / ramp_s;
    return speed_mps * ramp_s * s * s * s * (1.0 - s / 2);
}

DriveMotion::DriveMotion(const SimbodyMatterSubsystem& matter, double ramp_s)
    : subsystem_(matter.getMySubsystemIndex()), ramp_s_(ramp_s) {}

void DriveMotion::realizeTopology(State& state) const {
    speedIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(0.0));
    radiusIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(1.0));
}

void DriveMotion::setTarget(State& state, double speed, double radius) const {
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, speedIndex_)) = speed;
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, radiusIndex_)) = radius;
}

DriveLaw DriveMotion::lawIn(const State& s, double& radius) const {
    radius = Value<Real>::downcast(s.getDiscreteVariable(subsystem_, radiusIndex_));
    return DriveLaw{Value<Real>::downcast(s.getDiscreteVariable(subsystem_, speedIndex_)), ramp_s_};
}

void DriveMotion::calcPrescribedVelocity(const State& s, int nu, Real* u) const {
    double r = 1;
    const DriveLaw law = lawIn(s, r);
    u[0] = law.speedAt(s.getTime()) / r;
}

void DriveMotion::calcPrescribedVelocityDot(const State& s, int nu, Real* udot) const {
    double r = 1;
    const DriveLaw law = lawIn(s, r);
    udot[0] = law.accelerationAt(s.getTime()) / r;
}

}  // namespace forkbench

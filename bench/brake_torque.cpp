#include "bench/brake_torque.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

using namespace SimTK;

BrakeTorque::BrakeTorque(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                         std::vector<MobilizedBodyIndex> wheels, const BrakeSpec& spec)
    : matter_(matter), subsystem_(forces.getMySubsystemIndex()), wheels_(std::move(wheels)), spec_(spec) {}

void BrakeTorque::realizeTopology(State& state) const {
    startIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(Infinity));
    demandIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(0.0));
    riseIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(1.0));
}

void BrakeTorque::setApplication(State& state, double start, double demand, double rise) const {
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, startIndex_)) = start;
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, demandIndex_)) = demand;
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, riseIndex_)) = rise;
}

double BrakeTorque::calcTorque(const State& state, MobilizedBodyIndex wheel) const {
    const double start = Value<Real>::downcast(state.getDiscreteVariable(subsystem_, startIndex_));
    const double t = state.getTime();
    if (!(t > start)) return 0.0;
    const double rise = Value<Real>::downcast(state.getDiscreteVariable(subsystem_, riseIndex_));
    const double demand = Value<Real>::downcast(state.getDiscreteVariable(subsystem_, demandIndex_));
    const double s = std::min(1.0, (t - start) / rise);
    const double omega = matter_.getMobilizedBody(wheel).getOneU(state, MobilizerUIndex(0));
    return -demand * spec_.max_torque_N_m * s * s * (3 - 2 * s) * std::tanh(omega / spec_.lock_speed_rad_s);
}

void BrakeTorque::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
    for (MobilizedBodyIndex w : wheels_)
        matter_.getMobilizedBody(w).applyOneMobilityForce(state, MobilizerUIndex(0), calcTorque(state, w), mobilityForces);
}

}  // namespace forkbench

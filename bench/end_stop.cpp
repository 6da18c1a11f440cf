#include "bench/end_stop.h"

#include "bench/contact_law.h"

#include <cmath>

namespace forkbench {

using namespace SimTK;

EndStop::EndStop(const GeneralForceSubsystem& forces, const MobilizedBody& slide, double bottom_m, double top_m,
                 EndStopSpec law)
    : subsystem_(forces.getMySubsystemIndex()), slide_(slide), bottom_(bottom_m), top_(top_m), law_(law) {
    buffer_.stiffness_N_per_m_pow = law.stiffness_N_per_m_pow;
    buffer_.exponent = law.exponent;
    buffer_.damping_max_N_s_per_m = law.damping_max_N_s_per_m;
    buffer_.full_damping_depth_m = law.full_damping_depth_m;
}

void EndStop::realizeTopology(State& state) const { workIndex_ = state.allocateZ(subsystem_, Vector(1, 0.0)); }

EndStop::Contact EndStop::calcContact(const State& state) const {
    const double q = slide_.getOneQ(state, MobilizerQIndex(0)), u = slide_.getOneU(state, MobilizerUIndex(0));
    Contact c;
    if (q < bottom_) {
        c = {bottom_ - q, -u, 0, 0, 1.0};
    } else if (q > top_) {
        c = {q - top_, u, 0, 0, -1.0};
    } else {
        return c;
    }
    c.elastic_N = law_.stiffness_N_per_m_pow * std::pow(c.depth_m, law_.exponent);
    c.force_N = calcImpactNormalForce(buffer_, c.depth_m, c.depthRate_mps);
    return c;
}

EndStop::Reading EndStop::read(const State& state) const {
    const Contact c = calcContact(state);
    return {-c.sign * c.depth_m, c.sign * c.force_N, state.getZ(subsystem_)[workIndex_]};
}

void EndStop::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
    const Contact c = calcContact(state);
    if (c.sign != 0) slide_.applyOneMobilityForce(state, MobilizerUIndex(0), c.sign * c.force_N, mobilityForces);
}

Real EndStop::calcPotentialEnergy(const State& state) const {
    const Contact c = calcContact(state);
    return c.sign == 0 ? 0.0 : c.elastic_N * c.depth_m / (law_.exponent + 1);
}

void EndStop::realizeDynamics(const State& state) const {
    const Contact c = calcContact(state);
    state.updZDot(subsystem_)[workIndex_] = (c.force_N - c.elastic_N) * c.depthRate_mps;
}

}  // namespace forkbench

#include "bench/roller_friction.h"

#include <cmath>

namespace forkbench {

using namespace SimTK;

RollerFriction::RollerFriction(const GeneralForceSubsystem& forces, const MobilizedBody& slide, double jointZ_m,
                               const std::array<GuideRollerSpec, 2>& rollers, RollerFrictionSpec law)
    : subsystem_(forces.getMySubsystemIndex()), slide_(slide), jointZ_m_(jointZ_m), rollers_(rollers), law_(law) {}

void RollerFriction::realizeTopology(State& state) const {
    // N_lag starts at zero: at standstill the friction is zero whatever it is, and it reaches
    // the slide's load within a few lags of the start, before the lift moves.
    normalIndex_ = state.allocateZ(subsystem_, Vector(1, 0.0));
    workIndex_ = state.allocateZ(subsystem_, Vector(1, 0.0));
}

double RollerFriction::calcForce_N(const State& state) const {
    const double v = slide_.getOneU(state, MobilizerUIndex(0));
    const double normal = std::max(0.0, state.getZ(subsystem_)[normalIndex_]);
    return -law_.coefficient * normal * std::tanh(v / law_.regularisation_speed_mps);
}

RollerFriction::Reading RollerFriction::read(const State& state) const {
    const Vector& z = state.getZ(subsystem_);
    return {z[normalIndex_], calcForce_N(state), z[workIndex_]};
}

void RollerFriction::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
    slide_.applyOneMobilityForce(state, MobilizerUIndex(0), calcForce_N(state), mobilityForces);
}

void RollerFriction::realizeDynamics(const State& state) const {
    state.updZDot(subsystem_)[workIndex_] = -calcForce_N(state) * slide_.getOneU(state, MobilizerUIndex(0));
}

void RollerFriction::realizeAcceleration(const State& state) const {
    const RollerLoads loads =
        shareOverRollers(slide_, state, jointZ_m_, rollers_, slide_.findMobilizerReactionOnBodyAtMInGround(state));
    state.updZDot(subsystem_)[normalIndex_] =
        (loads.calcNormalSum_N() - state.getZ(subsystem_)[normalIndex_]) / law_.normal_load_lag_s;
}

}  // namespace forkbench

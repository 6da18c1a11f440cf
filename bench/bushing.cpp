#include "bench/bushing.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forkbench {

using namespace SimTK;

namespace {
Vec3 toVec3(const Vec3d& a) { return Vec3(a[0], a[1], a[2]); }
}  // namespace

BushingLoad LinearBushingLaw::calcLoad(const BushingDeflection& d) const {
    BushingLoad load;
    const Vec3 kt = toVec3(spec_.stiffness_translation_N_per_m), ct = toVec3(spec_.damping_translation_N_s_per_m);
    const Vec3 kr = toVec3(spec_.stiffness_rotation_N_m_per_rad), cr = toVec3(spec_.damping_rotation_N_m_s_per_rad);
    for (int i = 0; i < 3; ++i) {
        load.force_A[i] = -(kt[i] * d.translation_m[i] + ct[i] * d.translationRate_mps[i]);
        load.moment_A[i] = -(kr[i] * d.rotation_rad[i] + cr[i] * d.rotationRate_radps[i]);
    }
    return load;
}

namespace {
/// Inside the play a residual stiffness of this fraction of k remains (the rattle of
/// grease and seals): it keeps the static Newton solve well posed where a body floats in
/// its gap, and is negligible in the dynamics.
constexpr double kPlayStiffnessFraction = 1e-4;

/// Width of the engagement at the end of the play, as a fraction of the play: the contact
/// stiffness comes in over about a per cent of the gap instead of at once. A kink would stall
/// the static solve of a joint resting just at its stop (the force jumps from 1e-4 k to k
/// between two finite-difference probes), and it is no more physical than a smooth onset.
constexpr double kEngagementWidthFraction = 0.01;

/// w ln(1 + e^(x/w)), without overflow: ~0 for x << -w, ~x for x >> w.
double softPlus(double x, double w) {
    return x > 0 ? x + w * std::log1p(std::exp(-x / w)) : w * std::log1p(std::exp(x / w));
}

/// Spring with play: (almost) no force inside +-gap, linear beyond; damping while engaged.
double deadBand(double d, double v, double k, double c, double gap) {
    const double inner = -kPlayStiffnessFraction * k * d;
    if (gap <= 0) return inner - (k * d + c * v);
    const double w = kEngagementWidthFraction * gap;
    const double e = std::abs(d) - gap;                  // engagement beyond the play
    const double engaged = 1.0 / (1.0 + std::exp(-e / w));  // d softPlus / de
    return inner - std::copysign(k * softPlus(e, w), d) - engaged * c * v;
}
}  // namespace

BushingLoad NonlinearBushingLaw::calcLoad(const BushingDeflection& d) const {
    const BushingLawSpec& p = spec_;
    BushingLoad load;
    for (int i = 0; i < 3; ++i) {
        const double kt = p.stiffness_translation_N_per_m[i], ct = p.damping_translation_N_s_per_m[i];
        const double kr = p.stiffness_rotation_N_m_per_rad[i], cr = p.damping_rotation_N_m_s_per_rad[i];
        const double dt = d.translation_m[i], vt = d.translationRate_mps[i];
        const double dr = d.rotation_rad[i], vr = d.rotationRate_radps[i];
        switch (p.law) {
        case BushingLawType::DeadBand:
            load.force_A[i] = deadBand(dt, vt, kt, ct, p.gap_translation_m[i]);
            load.moment_A[i] = deadBand(dr, vr, kr, cr, p.gap_rotation_rad[i]);
            break;
        case BushingLawType::Progressive: {
            const double r = dt / p.progressive_reference_m;
            load.force_A[i] = -(kt * dt * (1 + r * r) + ct * vt);
            load.moment_A[i] = -(kr * dr + cr * vr);
            break;
        }
        case BushingLawType::Support:  // the forces below
        case BushingLawType::Linear:   // not a law of this class (makeBushingLaw)
            load.moment_A[i] = -(kr * dr + cr * vr);
            break;
        }
    }
    if (p.law == BushingLawType::Support) {
        const double dz = d.translation_m[2];
        const double fz = dz < 0 ? std::max(0.0, -(p.stiffness_translation_N_per_m[2] * dz +
                                                   p.damping_translation_N_s_per_m[2] * d.translationRate_mps[2]))
                                 : 0.0;
        load.force_A[2] = fz - p.support_preload_N;  // the stop pushes, the strap pulls
        for (int i = 0; i < 2; ++i) {
            const double friction = -p.friction_mu * fz * std::tanh(d.translationRate_mps[i] / p.friction_velocity_mps);
            load.force_A[i] = friction + deadBand(d.translation_m[i], d.translationRate_mps[i],
                                                  p.stiffness_translation_N_per_m[i],
                                                  p.damping_translation_N_s_per_m[i], p.gap_translation_m[i]);
        }
        if (fz == 0.0) load.moment_A = Vec3(0);  // lifted: nothing holds it flat
    }
    return load;
}

std::shared_ptr<const BushingLaw> makeBushingLaw(const BushingLawSpec& spec) {
    switch (spec.law) {
    case BushingLawType::Linear: return std::make_shared<LinearBushingLaw>(spec);
    case BushingLawType::DeadBand:
    case BushingLawType::Progressive:
    case BushingLawType::Support: return std::make_shared<NonlinearBushingLaw>(spec);
    }
    throw std::logic_error("BushingLawType out of range");
}

BushingForce::BushingForce(const GeneralForceSubsystem& forces, const MobilizedBody& parent, const Transform& X_PA,
                           const MobilizedBody& child, const Transform& X_CB, std::shared_ptr<const BushingLaw> law)
    : subsystem_(forces.getMySubsystemIndex()), parent_(parent), X_PA_(X_PA), child_(child), X_CB_(X_CB),
      law_(std::move(law)) {}

void BushingForce::realizeTopology(State& state) const {
    // Copied from a blank: inlining Rotation's default constructor into the new Value trips a
    // false -Warray-bounds in GCC 12.
    static const BushingSample blank;
    sampleIndex_ = state.allocateLazyCacheEntry(subsystem_, Stage::Velocity, new Value<BushingSample>(blank));
}

BushingSample BushingForce::calcSample(const State& state) const {
    if (state.isCacheValueRealized(subsystem_, sampleIndex_))
        return Value<BushingSample>::downcast(state.getCacheEntry(subsystem_, sampleIndex_));
    return calcSample(state, parent_.getBodyTransform(state), child_.getBodyTransform(state));
}

BushingSample BushingForce::calcSample(const State& state, const Transform& X_GP, const Transform& X_GC) const {
    // One cache read per body (Simbody's getters are costly); station kinematics by hand.
    BushingSample s;
    const SpatialVec& V_GP = parent_.getBodyVelocity(state);
    const SpatialVec& V_GC = child_.getBodyVelocity(state);
    const Transform X_GA = X_GP * X_PA_;
    const Transform X_GB = X_GC * X_CB_;
    const Transform X_AB = ~X_GA * X_GB;
    s.R_GA = X_GA.R();
    s.R_GB = X_GB.R();
    s.point_G = X_GB.p();
    s.deflection.translation_m = X_AB.p();
    s.deflection.rotation_rad = X_AB.R().convertRotationToBodyFixedXYZ();
    const Vec3& wA = V_GP[0];
    const Vec3& wB = V_GC[0];
    const Vec3 vA = V_GP[1] + cross(wA, X_GA.p() - X_GP.p());
    const Vec3 vB = V_GC[1] + cross(wB, X_GB.p() - X_GC.p());
    // Rate of the relative position as seen in the rotating frame A.
    s.deflection.translationRate_mps = ~X_GA.R() * (vB - vA - cross(wA, X_GB.p() - X_GA.p()));
    s.deflection.rotationRate_radps = ~X_GA.R() * (wB - wA);
    s.load = law_->calcLoad(s.deflection);
    return s;
}

void BushingForce::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const Transform& X_GP = parent_.getBodyTransform(state);
    const Transform& X_GC = child_.getBodyTransform(state);
    BushingSample& s = Value<BushingSample>::updDowncast(state.updCacheEntry(subsystem_, sampleIndex_));
    s = calcSample(state, X_GP, X_GC);
    state.markCacheValueRealized(subsystem_, sampleIndex_);
    const Vec3 f_G = s.R_GA * s.load.force_A;
    const Vec3 m_G = s.R_GA * s.load.moment_A;
    // Spatial forces about each body origin, in Ground; the parent gets the reaction at
    // the same point in space.
    const Vec3 fromChild = s.point_G - X_GC.p();
    const Vec3 fromParent = s.point_G - X_GP.p();
    bodyForces[child_.getMobilizedBodyIndex()] += SpatialVec(m_G + cross(fromChild, f_G), f_G);
    bodyForces[parent_.getMobilizedBodyIndex()] -= SpatialVec(m_G + cross(fromParent, f_G), f_G);
}

}  // namespace forkbench

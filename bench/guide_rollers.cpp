#include "bench/guide_rollers.h"

#include <cmath>

namespace forkbench {

using namespace SimTK;

double RollerLoads::calcNormalSum_N() const {
    return std::abs(lowerFx) + std::abs(lowerFy) + std::abs(upperFx) + std::abs(upperFy);
}

RollerLoads shareOverRollers(const MobilizedBody& slide, const State& s, double jointZ_m,
                             const std::array<GuideRollerSpec, 2>& rollers, const SpatialVec& reactionOnSlideAtM_G) {
    const Rotation& R_GP = slide.getParentMobilizedBody().getBodyRotation(s);
    // The guide's reaction on the sliding body, turned round: the slide's load on the guide.
    const Vec3 F = ~R_GP * -reactionOnSlideAtM_G[1], M = ~R_GP * -reactionOnSlideAtM_G[0];
    const double q = slide.getOneQ(s, MobilizerQIndex(0)), pointZ = jointZ_m + q;
    const double dl = rollers[0].z_m + (rollers[0].onSlidingBody ? q : 0.0) - pointZ;
    const double du = rollers[1].z_m + (rollers[1].onSlidingBody ? q : 0.0) - pointZ;
    RollerLoads r;
    r.upperFx = (M[1] - dl * F[0]) / (du - dl);
    r.lowerFx = F[0] - r.upperFx;
    r.upperFy = (-M[0] - dl * F[1]) / (du - dl);
    r.lowerFy = F[1] - r.upperFy;
    return r;
}

}  // namespace forkbench

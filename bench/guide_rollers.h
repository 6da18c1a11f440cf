#pragma once
/// The loads on a slide's guide rollers: the slide's reaction across its axis (the Slider
/// mobilizer's, Simbody's rigid guide) shared by its two roller pairs at their current heights
/// as a statically determinate beam on two supports.
#include "bench/simbody.h"
#include "bench/vehicle_spec.h"

#include <array>

namespace forkbench {

/// The two roller pairs' loads across a slide (x fore-aft, y lateral of the guiding body) [N].
struct RollerLoads {
    double lowerFx = 0, lowerFy = 0, upperFx = 0, upperFy = 0;
    /// The sum of the pairs' load magnitudes, what their friction is proportional to.
    double calcNormalSum_N() const;
};

/// `slide`'s reaction `reactionOnSlideAtM_G` (the guide's spatial force on the sliding body at
/// its mobilizer frame, in Ground: calcMobilizerReactionForces' entry) on the body it runs in,
/// shared by the roller pairs: with the force F and moment M about the mobilizer point in the
/// guiding body's frame and the pairs d_l, d_u above it, N_l + N_u = F_x and
/// d_l N_l + d_u N_u = M_y (and -M_x for y). `jointZ_m` is the joint's height at the design
/// position (vehicle frame). Needs Stage::Position.
RollerLoads shareOverRollers(const SimTK::MobilizedBody& slide, const SimTK::State& state, double jointZ_m,
                             const std::array<GuideRollerSpec, 2>& rollers, const SimTK::SpatialVec& reactionOnSlideAtM_G);

}  // namespace forkbench

#pragma once
/// The line between two attachment points on two bodies (a cylinder's eyes): its direction
/// from the first to the second, its length and the rate that length changes at. Shared by
/// the hydraulic cylinders, which push along it.
#include "bench/simbody.h"

#include <array>
#include <map>
#include <string>

namespace forkbench {

struct AttachmentLine {
    SimTK::UnitVec3 direction_G;  ///< from point 1 to point 2, in Ground
    double length_m = 0;
    double rate_mps = 0;          ///< d(length)/dt
};

/// A point given in the vehicle frame at the design position (a Vec3d) as a station of `body`, whose
/// frame origin (its joint location) `origins` gives; body frames are parallel to the
/// vehicle's at build time.
SimTK::Vec3 toBodyStation(const std::map<std::string, std::array<double, 3>>& origins, const std::string& body,
                          const std::array<double, 3>& point_m);

/// Needs Stage::Velocity.
AttachmentLine calcAttachmentLine(const SimTK::State& state, const SimTK::MobilizedBody& body1, const SimTK::Vec3& s1_B,
                                  const SimTK::MobilizedBody& body2, const SimTK::Vec3& s2_B);

}  // namespace forkbench

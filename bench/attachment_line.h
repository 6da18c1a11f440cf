#pragma once
/// The line between two attachment points on two bodies (a cylinder's eyes, a chain's
/// strand): its direction from the first to the second, its length and the rate that length
/// changes at. Shared by the cylinders and the lift chains, which pull or push along it.
/// The station kinematics are done by hand from one read of each body's transform and
/// velocity: Simbody's per-station getters read (and check) the cache again on every call,
/// which cost more than the line itself.
#include "bench/simbody.h"

#include <array>
#include <map>
#include <string>

namespace forkbench {

/// A body-fixed point's place and velocity in Ground, and its offset from the body's origin
/// (where a force on it is applied as a spatial force).
struct StationMotion {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 offset_G;    ///< from the body's origin to the point, in Ground
    SimTK::Vec3 location_G;
    SimTK::Vec3 velocity_G;
};

/// Needs Stage::Velocity.
StationMotion calcStationMotion(const SimTK::State& state, const SimTK::MobilizedBody& body, const SimTK::Vec3& s_B);

/// Adds force `f_G` applied at the point to the body's spatial force (about its origin).
void applyAtStation(const StationMotion& point, const SimTK::Vec3& f_G, SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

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

AttachmentLine calcAttachmentLine(const StationMotion& point1, const StationMotion& point2);

/// Needs Stage::Velocity.
AttachmentLine calcAttachmentLine(const SimTK::State& state, const SimTK::MobilizedBody& body1, const SimTK::Vec3& s1_B,
                                  const SimTK::MobilizedBody& body2, const SimTK::Vec3& s2_B);

/// A cylinder between two stations: the line, and its push (positive apart) applied to both
/// ends.
struct CylinderEnds {
    StationMotion end1, end2;
    AttachmentLine line;
};
CylinderEnds calcCylinderEnds(const SimTK::State& state, const SimTK::MobilizedBody& body1, const SimTK::Vec3& s1_B,
                              const SimTK::MobilizedBody& body2, const SimTK::Vec3& s2_B);
void applyPush(const CylinderEnds& ends, double push_N, SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

}  // namespace forkbench

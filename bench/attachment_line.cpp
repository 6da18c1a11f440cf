#include "bench/attachment_line.h"

namespace forkbench {

using namespace SimTK;

Vec3 toBodyStation(const std::map<std::string, std::array<double, 3>>& origins, const std::string& body,
                   const std::array<double, 3>& p) {
    const std::array<double, 3>& o = origins.at(body);
    return Vec3(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
}

StationMotion calcStationMotion(const State& state, const MobilizedBody& body, const Vec3& s_B) {
    const Transform& X_GB = body.getBodyTransform(state);
    const SpatialVec& V_GB = body.getBodyVelocity(state);
    StationMotion m;
    m.body = body.getMobilizedBodyIndex();
    m.offset_G = X_GB.R() * s_B;
    m.location_G = X_GB.p() + m.offset_G;
    m.velocity_G = V_GB[1] + cross(V_GB[0], m.offset_G);
    return m;
}

void applyAtStation(const StationMotion& point, const Vec3& f_G, Vector_<SpatialVec>& bodyForces) {
    bodyForces[point.body] += SpatialVec(cross(point.offset_G, f_G), f_G);
}

AttachmentLine calcAttachmentLine(const StationMotion& p1, const StationMotion& p2) {
    const Vec3 d = p2.location_G - p1.location_G;
    const Vec3 v = p2.velocity_G - p1.velocity_G;
    AttachmentLine line;
    line.length_m = d.norm();
    line.direction_G = UnitVec3(d / line.length_m, true);
    line.rate_mps = dot(v, d) / line.length_m;
    return line;
}

AttachmentLine calcAttachmentLine(const State& state, const MobilizedBody& body1, const Vec3& s1_B,
                                  const MobilizedBody& body2, const Vec3& s2_B) {
    return calcAttachmentLine(calcStationMotion(state, body1, s1_B), calcStationMotion(state, body2, s2_B));
}

CylinderEnds calcCylinderEnds(const State& state, const MobilizedBody& body1, const Vec3& s1_B,
                              const MobilizedBody& body2, const Vec3& s2_B) {
    CylinderEnds e{calcStationMotion(state, body1, s1_B), calcStationMotion(state, body2, s2_B), {}};
    e.line = calcAttachmentLine(e.end1, e.end2);
    return e;
}

void applyPush(const CylinderEnds& ends, double push_N, Vector_<SpatialVec>& bodyForces) {
    const Vec3 f = push_N * Vec3(ends.line.direction_G);  // on end 2, away from end 1
    applyAtStation(ends.end2, f, bodyForces);
    applyAtStation(ends.end1, -f, bodyForces);
}

}  // namespace forkbench

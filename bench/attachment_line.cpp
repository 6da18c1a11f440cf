#include "bench/attachment_line.h"

namespace forkbench {

using namespace SimTK;

Vec3 toBodyStation(const std::map<std::string, std::array<double, 3>>& origins, const std::string& body,
                   const std::array<double, 3>& p) {
    const std::array<double, 3>& o = origins.at(body);
    return Vec3(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
}

AttachmentLine calcAttachmentLine(const State& state, const MobilizedBody& body1, const Vec3& s1_B,
                                  const MobilizedBody& body2, const Vec3& s2_B) {
    const Vec3 d = body2.findStationLocationInGround(state, s2_B) - body1.findStationLocationInGround(state, s1_B);
    const Vec3 v = body2.findStationVelocityInGround(state, s2_B) - body1.findStationVelocityInGround(state, s1_B);
    AttachmentLine line;
    line.length_m = d.norm();
    line.direction_G = UnitVec3(d / line.length_m, true);
    line.rate_mps = dot(v, d) / line.length_m;
    return line;
}

}  // namespace forkbench

#include "bench/attachment_line.h"

namespace forkbench {

using namespace SimTK;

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

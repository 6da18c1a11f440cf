#include "bench/held_cylinder.h"

namespace forkbench {

using namespace SimTK;

HeldCylinder::HeldCylinder(const MobilizedBody& body1, const Vec3& s1_B, const MobilizedBody& body2, const Vec3& s2_B,
                           HeldCylinderSpec spec, double x0_m, double push0_N)
    : body1_(body1), body2_(body2), s1_B_(s1_B), s2_B_(s2_B), spec_(spec), x0_(x0_m), push0_(push0_N) {}

HeldCylinder::Reading HeldCylinder::readAlong(const AttachmentLine& line) const {
    Reading r;
    r.extension_m = line.length_m - spec_.retracted_length_m;
    r.rate_mps = line.rate_mps;
    r.column = calcHeldCylinder(spec_, x0_, push0_, r.extension_m);
    r.force_N = r.column.push_N - spec_.seal_damping_N_s_per_m * r.rate_mps;
    return r;
}

HeldCylinder::Reading HeldCylinder::read(const State& state) const {
    return readAlong(calcAttachmentLine(state, body1_, s1_B_, body2_, s2_B_));
}

void HeldCylinder::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const CylinderEnds ends = calcCylinderEnds(state, body1_, s1_B_, body2_, s2_B_);
    applyPush(ends, readAlong(ends.line).force_N, bodyForces);
}

}  // namespace forkbench

#include "bench/lift_chain.h"

#include "bench/attachment_line.h"

#include <algorithm>

namespace forkbench {

using namespace SimTK;

LiftChain::LiftChain(const MobilizedBody& anchorBody, const Vec3& anchor_B, const MobilizedBody& sheaveBody,
                     const Vec3& sheave_B, const MobilizedBody& carriageBody, const Vec3& carriage_B,
                     double unstretchedLength_m, double axialStiffness_N, double damping_N_s_per_m)
    : anchorBody_(anchorBody), sheaveBody_(sheaveBody), carriageBody_(carriageBody), anchor_B_(anchor_B),
      sheave_B_(sheave_B), carriage_B_(carriage_B), L0_(unstretchedLength_m), EA_(axialStiffness_N),
      c_(damping_N_s_per_m) {}

LiftChain::Strands LiftChain::calcStrands(const State& state) const {
    Strands s{calcStationMotion(state, anchorBody_, anchor_B_), calcStationMotion(state, sheaveBody_, sheave_B_),
              calcStationMotion(state, carriageBody_, carriage_B_), {}, {}, {}};
    const AttachmentLine a = calcAttachmentLine(s.anchor, s.sheave);
    const AttachmentLine b = calcAttachmentLine(s.carriage, s.sheave);
    s.up1_G = a.direction_G;
    s.up2_G = b.direction_G;
    s.reading.length_m = a.length_m + b.length_m;
    s.reading.rate_mps = a.rate_mps + b.rate_mps;
    if (s.reading.length_m > L0_)
        s.reading.tension_N = std::max(0.0, EA_ * (s.reading.length_m - L0_) / L0_ + c_ * s.reading.rate_mps);
    return s;
}

LiftChain::Reading LiftChain::read(const State& state) const { return calcStrands(state).reading; }

void LiftChain::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const Strands s = calcStrands(state);
    const double T = s.reading.tension_N;
    if (T == 0) return;
    applyAtStation(s.anchor, T * Vec3(s.up1_G), bodyForces);
    applyAtStation(s.carriage, T * Vec3(s.up2_G), bodyForces);
    applyAtStation(s.sheave, -T * (Vec3(s.up1_G) + Vec3(s.up2_G)), bodyForces);
}

}  // namespace forkbench

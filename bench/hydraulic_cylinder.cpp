#include "bench/hydraulic_cylinder.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

using namespace SimTK;

HydraulicCylinder::HydraulicCylinder(const GeneralForceSubsystem& forces, const MobilizedBody& body1, const Vec3& s1_B,
                                     const MobilizedBody& body2, const Vec3& s2_B, HydraulicCylinderSpec spec,
                                     ValveCommand command)
    : subsystem_(forces.getMySubsystemIndex()), body1_(body1), body2_(body2), s1_B_(s1_B), s2_B_(s2_B),
      spec_(spec), command_(std::move(command)) {}

void HydraulicCylinder::realizeTopology(State& state) const {
    oilIndex_ = state.allocateZ(subsystem_, Vector(1, spec_.dead_volume_m3));
}

double HydraulicCylinder::chamberVolume_m3(double extension_m) const {
    return spec_.dead_volume_m3 + spec_.piston_area_m2 * extension_m;
}

double HydraulicCylinder::extension_m(const State& state) const {
    const Vec3 d = body2_.getBodyTransform(state) * s2_B_ - body1_.getBodyTransform(state) * s1_B_;
    return d.norm() - spec_.retracted_length_m;
}

void HydraulicCylinder::setPressure(State& state, double p) const {
    body1_.getMatterSubsystem().getSystem().realize(state, Stage::Position);
    state.updZ(subsystem_)[oilIndex_] = chamberVolume_m3(extension_m(state)) * std::exp(p / spec_.bulk_modulus_Pa);
}

HydraulicCylinder::Reading HydraulicCylinder::readAlong(const State& state, const AttachmentLine& line) const {
    Reading r;
    r.extension_m = line.length_m - spec_.retracted_length_m;
    r.rate_mps = line.rate_mps;
    const double oil = state.getZ(subsystem_)[oilIndex_];
    r.pressure_Pa = std::max(0.0, spec_.bulk_modulus_Pa * std::log(oil / chamberVolume_m3(r.extension_m)));
    r.force_N = spec_.piston_area_m2 * r.pressure_Pa - spec_.seal_damping_N_s_per_m * r.rate_mps;
    r.flow_m3_per_s = calcValveFlow(spec_, command_.at(state.getTime()), r.pressure_Pa);
    return r;
}

HydraulicCylinder::Reading HydraulicCylinder::read(const State& state) const {
    return readAlong(state, calcAttachmentLine(state, body1_, s1_B_, body2_, s2_B_));
}

void HydraulicCylinder::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const CylinderEnds ends = calcCylinderEnds(state, body1_, s1_B_, body2_, s2_B_);
    applyPush(ends, readAlong(state, ends.line).force_N, bodyForces);
}

void HydraulicCylinder::realizeDynamics(const State& state) const {
    // The flow needs the pressure only, a function of the positions and the oil.
    const double oil = state.getZ(subsystem_)[oilIndex_];
    const double volume = chamberVolume_m3(extension_m(state));
    const double p = std::max(0.0, spec_.bulk_modulus_Pa * std::log(oil / volume));
    const double flow = calcValveFlow(spec_, command_.at(state.getTime()), p);
    // Oil at the chamber's pressure is denser than at zero gauge by m / V; into a void it
    // enters at zero gauge.
    state.updZDot(subsystem_)[oilIndex_] = flow * std::max(1.0, oil / volume);
}

}  // namespace forkbench

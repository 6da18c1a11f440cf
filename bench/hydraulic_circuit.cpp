#include "bench/hydraulic_circuit.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

using namespace SimTK;

HydraulicCircuit::HydraulicCircuit(const GeneralForceSubsystem& forces, std::vector<CylinderMount> cylinders,
                                   HydraulicCylinderSpec spec, ValveCommand command)
    : subsystem_(forces.getMySubsystemIndex()), cylinders_(std::move(cylinders)), spec_(spec),
      command_(std::move(command)) {}

void HydraulicCircuit::realizeTopology(State& state) const {
    oilIndex_ = state.allocateZ(subsystem_, Vector(1, spec_.dead_volume_m3 * static_cast<double>(cylinders_.size())));
}

double HydraulicCircuit::chamberVolume_m3(double length_m) const {
    return spec_.dead_volume_m3 + spec_.piston_area_m2 * (length_m - spec_.retracted_length_m);
}

double HydraulicCircuit::volume_m3(const State& state) const {
    double v = 0;
    for (const CylinderMount& c : cylinders_)
        v += chamberVolume_m3((c.body2->getBodyTransform(state) * c.s2_B - c.body1->getBodyTransform(state) * c.s1_B).norm());
    return v;
}

double HydraulicCircuit::pressure_Pa(const State& state, double volume) const {
    return std::max(0.0, spec_.bulk_modulus_Pa * std::log(state.getZ(subsystem_)[oilIndex_] / volume));
}

double HydraulicCircuit::valveFlow_m3_per_s(const State& state, double p) const {
    return static_cast<double>(cylinders_.size()) * calcValveFlow(spec_, command_.at(state.getTime()), p);
}

void HydraulicCircuit::setPressure(State& state, double p) const {
    cylinders_.front().body1->getMatterSubsystem().getSystem().realize(state, Stage::Position);
    state.updZ(subsystem_)[oilIndex_] = volume_m3(state) * std::exp(p / spec_.bulk_modulus_Pa);
}

HydraulicCircuit::Reading HydraulicCircuit::read(const State& state, std::size_t i) const {
    const CylinderMount& c = cylinders_.at(i);
    const AttachmentLine line = calcAttachmentLine(state, *c.body1, c.s1_B, *c.body2, c.s2_B);
    Reading r;
    r.extension_m = line.length_m - spec_.retracted_length_m;
    r.rate_mps = line.rate_mps;
    r.pressure_Pa = pressure_Pa(state, volume_m3(state));
    r.force_N = spec_.piston_area_m2 * r.pressure_Pa - spec_.seal_damping_N_s_per_m * r.rate_mps;
    r.flow_m3_per_s = valveFlow_m3_per_s(state, r.pressure_Pa);
    return r;
}

void HydraulicCircuit::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    std::vector<CylinderEnds> ends;
    ends.reserve(cylinders_.size());
    double volume = 0;
    for (const CylinderMount& c : cylinders_) {
        ends.push_back(calcCylinderEnds(state, *c.body1, c.s1_B, *c.body2, c.s2_B));
        volume += chamberVolume_m3(ends.back().line.length_m);
    }
    const double push = spec_.piston_area_m2 * pressure_Pa(state, volume);
    for (const CylinderEnds& e : ends)
        applyPush(e, push - spec_.seal_damping_N_s_per_m * e.line.rate_mps, bodyForces);
}

void HydraulicCircuit::realizeDynamics(const State& state) const {
    const double volume = volume_m3(state);
    const double oil = state.getZ(subsystem_)[oilIndex_];
    // Oil at the circuit's pressure is denser than at zero gauge by m / V; into a void it
    // enters at zero gauge.
    state.updZDot(subsystem_)[oilIndex_] = valveFlow_m3_per_s(state, pressure_Pa(state, volume)) * std::max(1.0, oil / volume);
}

}  // namespace forkbench

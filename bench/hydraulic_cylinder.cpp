#include "bench/hydraulic_cylinder.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

using namespace SimTK;

namespace {
/// Below zero gauge the column does not pull; this stiffness of the floor (per Pa of
/// suction, in units of the column's own beta / V) brings the pressure back within
/// microseconds, far quicker than anything the truck does.
constexpr double kCavitationRate_per_s = 1e4;
}  // namespace

double ValveCommand::at(double t) const {
    if (time_s.empty() || t < time_s.front()) return 0.0;
    if (t >= time_s.back()) return command.back();
    const auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - time_s.begin());
    const double w = (t - time_s[k - 1]) / (time_s[k] - time_s[k - 1]);
    return command[k - 1] + w * (command[k] - command[k - 1]);
}

double calcValveFlow(const HydraulicCylinderSpec& s, double u, double p) {
    double q = 0;
    if (u > 0) q = u * s.valve_flow_m3_per_s * std::sqrt(std::max(0.0, s.supply_pressure_Pa - p) / s.valve_nominal_drop_Pa);
    if (u < 0) q = u * s.valve_flow_m3_per_s * std::sqrt(std::max(0.0, p) / s.valve_nominal_drop_Pa);
    if (p > s.relief_pressure_Pa) q -= s.relief_gain_m3_per_s_Pa * (p - s.relief_pressure_Pa);
    return q;
}

HydraulicCylinder::HydraulicCylinder(const GeneralForceSubsystem& forces, const MobilizedBody& body1, const Vec3& s1_B,
                                     const MobilizedBody& body2, const Vec3& s2_B, HydraulicCylinderSpec spec,
                                     ValveCommand command)
    : subsystem_(forces.getMySubsystemIndex()), body1_(body1), body2_(body2), s1_B_(s1_B), s2_B_(s2_B),
      spec_(spec), command_(std::move(command)) {}

void HydraulicCylinder::realizeTopology(State& state) const {
    pressureIndex_ = state.allocateZ(subsystem_, Vector(1, 0.0));
}

void HydraulicCylinder::setPressure(State& state, double p) const { state.updZ(subsystem_)[pressureIndex_] = p; }

double HydraulicCylinder::getPressure(const State& state) const { return state.getZ(subsystem_)[pressureIndex_]; }

AttachmentLine HydraulicCylinder::calcLine(const State& state) const {
    return calcAttachmentLine(state, body1_, s1_B_, body2_, s2_B_);
}

double HydraulicCylinder::calcPush(const State& state, const AttachmentLine& line) const {
    // The column pushes, it never pulls (a slight suction is refilled, realizeDynamics).
    return spec_.piston_area_m2 * std::max(0.0, getPressure(state)) - spec_.seal_damping_N_s_per_m * line.rate_mps;
}

double HydraulicCylinder::calcForce(const State& state) const { return calcPush(state, calcLine(state)); }

void HydraulicCylinder::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const AttachmentLine line = calcLine(state);
    const Vec3 f = calcPush(state, line) * line.direction_G;  // on body 2, away from body 1
    body2_.applyForceToBodyPoint(state, s2_B_, f, bodyForces);
    body1_.applyForceToBodyPoint(state, s1_B_, -f, bodyForces);
}

void HydraulicCylinder::realizeDynamics(const State& state) const {
    const double p = getPressure(state);
    const AttachmentLine line = calcLine(state);
    const double extension = line.length_m - spec_.retracted_length_m;
    const double volume = spec_.dead_volume_m3 + spec_.piston_area_m2 * extension;
    const double stiffness = spec_.bulk_modulus_Pa / volume;  // dp per m^3
    double rate = stiffness * (calcValveFlow(spec_, command_.at(state.getTime()), p) -
                               spec_.piston_area_m2 * line.rate_mps);
    if (p < 0) rate += -kCavitationRate_per_s * p;  // the column refills instead of pulling
    state.updZDot(subsystem_)[pressureIndex_] = rate;
}

}  // namespace forkbench

#include "bench/valve_flow.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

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
    const double lowering = s.lowering_flow_m3_per_s > 0 ? s.lowering_flow_m3_per_s : s.valve_flow_m3_per_s;
    if (u < 0) q = u * lowering * std::sqrt(std::max(0.0, p) / s.valve_nominal_drop_Pa);
    if (p > s.relief_pressure_Pa) q -= s.relief_gain_m3_per_s_Pa * (p - s.relief_pressure_Pa);
    return q;
}

}  // namespace forkbench

#pragma once
/// Names built as a stem and a documented suffix: loads.csv channels (`hub_FL_Fz`, `lift_L_p`),
/// summary.json keys with their unit (`peak_pressure_Pa`).
#include <string>

namespace forkbench {

/// True when `name` is a stem followed by `suffix` (longer than the suffix alone).
inline bool hasNameSuffix(const std::string& name, const std::string& suffix) {
    return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace forkbench

#pragma once
/// The durability figures of a load case's chosen channels, one row each, as the report's
/// durability table prints them and as load_case_durability.csv keeps them: the extremes
/// with their instants, the rainflow count (ASTM E1049, residue as half cycles, no gate) and
/// the damage-equivalent loads, all from the same chain `forkbench loads` runs.
#include "loads/durability_analysis.h"
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

struct LoadChannelFigures {
    std::string name, unit;
    double max = 0, maxTime_s = 0, min = 0, minTime_s = 0;
    double largestRange = 0;  ///< largest rainflow range
    double cycles = 0;        ///< counted cycles (half cycles count 0.5)
    std::vector<double> del;  ///< one per settings.snExponents
};

/// The figures of each named channel that `loads` has, in the order given (absent names are
/// skipped: a vehicle without a lift has no lift channels).
std::vector<LoadChannelFigures> calcLoadChannelFigures(const TimeHistory& loads, const std::vector<std::string>& names,
                                                       const DurabilitySettings& settings);

/// The rows as CSV: channel,unit,max,t_max_s,min,t_min_s,largest_range,cycles,del_m<m>...
std::string formatLoadChannelFiguresCsv(const std::vector<LoadChannelFigures>& rows,
                                        const DurabilitySettings& settings);

}  // namespace forkbench

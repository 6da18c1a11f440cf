#include "reports/load_case_durability.h"

#include "common/number_format.h"

#include <algorithm>
#include <sstream>

namespace forkbench {

std::vector<LoadChannelFigures> calcLoadChannelFigures(const TimeHistory& loads, const std::vector<std::string>& names,
                                                       const DurabilitySettings& settings) {
    std::vector<LoadChannelFigures> rows;
    for (const std::string& name : names) {
        const Channel* channel = loads.find(name);
        if (!channel || channel->values.empty()) continue;
        const ChannelDurability d = analyseChannel(*channel, settings);
        LoadChannelFigures r;
        r.name = channel->name;
        r.unit = channel->unit;
        // A constant channel has no turning point: its first sample is both extremes.
        const Peak first{channel->values.front(), 0, true};
        const Peak& hi = d.maxima.empty() ? first : d.maxima.front();
        const Peak& lo = d.minima.empty() ? first : d.minima.front();
        r.max = hi.value;
        r.maxTime_s = loads.time_s[hi.index];
        r.min = lo.value;
        r.minTime_s = loads.time_s[lo.index];
        for (const Cycle& c : d.cycles) {
            r.largestRange = std::max(r.largestRange, c.range);
            r.cycles += c.count;
        }
        r.del = d.del;
        rows.push_back(std::move(r));
    }
    return rows;
}

std::string formatLoadChannelFiguresCsv(const std::vector<LoadChannelFigures>& rows,
                                        const DurabilitySettings& settings) {
    std::ostringstream out;
    out << "channel,unit,max,t_max_s,min,t_min_s,largest_range,cycles";
    for (double m : settings.snExponents) out << ",del_m" << formatSignificant(m, 3);
    out << "\n";
    for (const LoadChannelFigures& r : rows) {
        out << r.name << ',' << r.unit << ',' << formatSignificant(r.max, 9) << ',' << formatSignificant(r.maxTime_s, 9)
            << ',' << formatSignificant(r.min, 9) << ',' << formatSignificant(r.minTime_s, 9) << ','
            << formatSignificant(r.largestRange, 9) << ',' << formatSignificant(r.cycles, 9);
        for (double del : r.del) out << ',' << formatSignificant(del, 9);
        out << "\n";
    }
    return out.str();
}

}  // namespace forkbench

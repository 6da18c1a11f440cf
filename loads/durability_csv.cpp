#include "loads/durability_csv.h"

#include "common/file_output.h"
#include "common/number_format.h"

namespace forkbench {

namespace {
void appendCells(std::string& out, std::initializer_list<std::string> cells) {
    bool first = true;
    for (const std::string& c : cells) {
        if (!first) out += ',';
        out += c;
        first = false;
    }
    out += '\n';
}
}  // namespace

std::string formatRainflowCsv(const std::vector<ChannelDurability>& channels) {
    std::string out = "channel,range,mean,count\n";
    for (const auto& ch : channels)
        for (const Cycle& c : ch.cycles)
            appendCells(out, {ch.name, formatNumber(c.range), formatNumber(c.mean), formatNumber(c.count)});
    return out;
}

std::string formatDelCsv(const std::vector<ChannelDurability>& channels, const DurabilitySettings& settings) {
    std::string out = "channel,exponent,n_eq,del\n";
    for (const auto& ch : channels)
        for (std::size_t k = 0; k < settings.snExponents.size(); ++k)
            appendCells(out, {ch.name, formatNumber(settings.snExponents[k]),
                              formatNumber(settings.equivalentCycles), formatNumber(ch.del.at(k))});
    return out;
}

std::string formatPeaksCsv(const std::vector<ChannelDurability>& channels, const std::vector<double>& time_s) {
    std::string out = "channel,time_s,value,kind\n";
    for (const auto& ch : channels) {
        for (const Peak& p : ch.maxima)
            appendCells(out, {ch.name, formatNumber(time_s.at(p.index)), formatNumber(p.value), "max"});
        for (const Peak& p : ch.minima)
            appendCells(out, {ch.name, formatNumber(time_s.at(p.index)), formatNumber(p.value), "min"});
    }
    return out;
}

std::string formatDamageCsv(const std::vector<ChannelDurability>& channels) {
    std::string out = "channel,damage\n";
    for (const auto& ch : channels)
        if (ch.damage) appendCells(out, {ch.name, formatNumber(*ch.damage)});
    return out;
}

std::string formatRangeMeanCsv(const std::vector<ChannelDurability>& channels) {
    std::string out = "channel,unit,range_low,range_high,mean_low,mean_high,count\n";
    for (const auto& ch : channels) {
        const RangeMeanMatrix& m = ch.matrix;
        for (std::size_t r = 0; r < m.rangeBins(); ++r)
            for (std::size_t b = 0; b < m.meanBins(); ++b) {
                const double n = m.count(r, b);
                if (n == 0) continue;
                appendCells(out, {ch.name, ch.unit, formatNumber(m.rangeEdges[r]), formatNumber(m.rangeEdges[r + 1]),
                                  formatNumber(m.meanEdges[b]), formatNumber(m.meanEdges[b + 1]), formatNumber(n)});
            }
    }
    return out;
}

std::string formatLevelCrossingsCsv(const std::vector<ChannelDurability>& channels) {
    std::string out = "channel,unit,level,up_crossings\n";
    for (const auto& ch : channels)
        for (std::size_t k = 0; k < ch.levels.size(); ++k)
            appendCells(out, {ch.name, ch.unit, formatNumber(ch.levels[k]), std::to_string(ch.upCrossings.at(k))});
    return out;
}

}  // namespace forkbench

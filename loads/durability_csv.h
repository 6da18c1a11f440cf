#pragma once
/// The CSV result files of `forkbench loads` (docs/interface.md), one function per
/// file, each returning the whole text with its header line. Numbers are written in their
/// shortest round-trip form (formatNumber). Ranges, means, levels, values and DELs are in
/// the channel's unit.
///
/// | file                | columns                                                   |
/// |---------------------|-----------------------------------------------------------|
/// | rainflow.csv        | channel,range,mean,count                                  |
/// | del.csv             | channel,exponent,n_eq,del                                 |
/// | peaks.csv           | channel,time_s,value,kind          (kind: max or min)     |
/// | damage.csv          | channel,damage                     (with a Basquin line)  |
/// | range_mean.csv      | channel,unit,range_low,range_high,mean_low,mean_high,count|
/// | level_crossings.csv | channel,unit,level,up_crossings                           |
/// range_mean.csv lists the non-empty cells of each channel's matrix only.
#include "loads/durability_analysis.h"
#include "common/number_format.h"

#include <string>
#include <vector>

namespace forkbench {

std::string formatRainflowCsv(const std::vector<ChannelDurability>& channels);
std::string formatDelCsv(const std::vector<ChannelDurability>& channels, const DurabilitySettings& settings);
/// `time_s` is the record's time column (Peak::index points into it).
std::string formatPeaksCsv(const std::vector<ChannelDurability>& channels, const std::vector<double>& time_s);
std::string formatDamageCsv(const std::vector<ChannelDurability>& channels);
std::string formatRangeMeanCsv(const std::vector<ChannelDurability>& channels);
std::string formatLevelCrossingsCsv(const std::vector<ChannelDurability>& channels);

}  // namespace forkbench

#pragma once
/// A set of channels sampled on one uniform time base, the unit of exchange between the
/// bench (simulated sensors and loads), the measured datasets and the durability tools.
///
/// CSV layout (docs/data-format.md): header line, comma separated, first column
/// `time_s`, then one column per channel. A column name may carry its unit in brackets,
/// `hub_FL_Fz [N]`; measured acceleration columns carry none (their unit is m/s^2).
#include <istream>
#include <string>
#include <vector>

namespace forkbench {

struct Channel {
    std::string name;    ///< e.g. "FL_az" or "hub_FL_Fz"
    std::string unit;    ///< e.g. "m/s^2", "N", "N m"; empty if the header gave none
    std::vector<double> values;
};

struct TimeHistory {
    std::vector<double> time_s;
    std::vector<Channel> channels;

    std::size_t sampleCount() const { return time_s.size(); }
    /// Sample step from the first two samples [s]; 0 with fewer than two samples.
    double sampleStep() const { return time_s.size() > 1 ? time_s[1] - time_s[0] : 0.0; }
    /// The channel with this name, or nullptr.
    const Channel* find(const std::string& name) const;
    /// @throws InputError naming `name` and the available channels.
    const Channel& get(const std::string& name) const;
    Channel& add(const std::string& name, const std::string& unit);
};

/// The samples [first, end) whose times lie in [begin_s, end_s], within a millionth of a step
/// at both ends (so a window given in seconds keeps its end samples whatever the rounding).
struct SampleRange {
    std::size_t first = 0, end = 0;
};
SampleRange sampleRangeOf(const TimeHistory& h, double begin_s, double end_s);

/// `every_s` as the nearest whole number of sample steps, at least one.
std::size_t samplesPer(const TimeHistory& h, double every_s);

/// Of that range every samplesPer(h, every_s)-th sample, from its first on.
std::vector<std::size_t> sampleIndicesEvery(const TimeHistory& h, double begin_s, double end_s, double every_s);

/// How strictly the reader checks the time column.
struct CsvReadOptions {
    /// Relative tolerance on the uniform step (a CSV with 6-digit times still passes).
    double stepTolerance = 1e-6;
    /// When true a column name without a bracketed unit gets this default unit.
    std::string defaultUnit = "";
};

/// Reads a CSV in the data layout. Every error names the file, the line and the column:
/// a missing or misnamed `time_s` column, duplicate column names, rows with the wrong
/// number of cells, empty or non-numeric cells, NaN/inf, a time column that is not
/// strictly increasing or not uniform.
/// @throws InputError
TimeHistory readTimeHistoryCsv(const std::string& path, const CsvReadOptions& options = {});

/// The same from a stream holding the text of `file` (named in messages).
TimeHistory readTimeHistoryCsv(std::istream& in, const std::string& file, const CsvReadOptions& options = {});

/// Column header text for a channel: `name [unit]`, or `name` if the unit is empty.
std::string csvColumnName(const Channel& channel);

/// Writes the CSV atomically (write-and-rename). With `unitsInHeader` false the header
/// holds bare channel names (the layout of measured acceleration files).
void writeTimeHistoryCsv(const std::string& path, const TimeHistory& history,
                         bool unitsInHeader = true);

}  // namespace forkbench

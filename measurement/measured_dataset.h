#pragma once
/// A measured test as a folder (docs/data-format.md): test.json, the run average and
/// every single run, validated against each other. The runs are CSV files or RPC III time
/// histories (measured_rpc3.h), all of one format.
///
/// Every acceleration column is `<SENSOR>_a<axis>` of a sensor listed in test.json (axis x, y
/// or z; x and z required for every sensor), in m/s^2 (a bracketed unit other than m/s^2 is
/// an error), with exactly round(record_length_s x sample_rate_hz) rows starting at 0 s with
/// the step 1 / sample_rate_hz. When test.json declares `channels` the header must hold
/// exactly those; when it declares `runs` there must be that many run files. Errors name
/// file, line and column.
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

struct MeasuredDataset {
    TestDefinition test;
    TimeHistory average;              ///< average.csv; every channel's unit is "m/s^2"
    std::vector<TimeHistory> runs;    ///< runs/run_01.csv (or .rsp), run_02.csv, ... in run order
    std::vector<std::string> runFiles;
};

/// Reads and validates `<folder>/test.json`, `<folder>/average.csv` and `<folder>/runs/`.
/// Run files are the `run_<number>.csv` or the `run_<number>.rsp` in runs/ (both kinds in one
/// folder is an error), numbered 1 .. N without gaps (another `.csv` or `.rsp` there is an
/// error; other files are ignored). Without a `runs` entry in test.json a missing runs/
/// folder means no runs. Runs must share the average's columns.
/// @throws InputError naming file, line and column.
MeasuredDataset readMeasuredDataset(const std::string& folder);

/// One measured-layout CSV checked against `test` as described above.
/// @throws InputError naming file, line and column.
TimeHistory readMeasuredCsv(const std::string& path, const TestDefinition& test);
/// The same from a stream holding the text of `file` (named in messages).
TimeHistory readMeasuredCsv(std::istream& in, const std::string& file, const TestDefinition& test);

/// One run file checked against `test` as above: a `.rsp` file as RPC III (its DESC.CHAN_n
/// names checked as a CSV header's columns are, measured_rpc3.h for the rest), any other
/// as CSV. @throws InputError naming the file and the line and column or header keyword.
TimeHistory readMeasuredRun(const std::string& path, const TestDefinition& test);

/// Run-to-run scatter of one channel.
struct ChannelRepeatability {
    std::string channel;
    /// RMS over time of the across-run standard deviation, sqrt(mean_t s(t)^2) [m/s^2].
    double stdDevRms_mps2 = 0;
    /// RMS over time of the run average, for scale [m/s^2].
    double averageRms_mps2 = 0;
};

struct RunRepeatability {
    /// Per channel and sample, the sample standard deviation across the runs (N - 1 in the
    /// denominator), s(t) = sqrt(sum_r (x_r(t) - mean(t))^2 / (N - 1)), on the runs' time base.
    TimeHistory stdDev_mps2;
    std::vector<ChannelRepeatability> channels;  ///< in the runs' column order
};

/// @throws InputError with fewer than two runs or runs that do not share channels and length.
RunRepeatability calcRunRepeatability(const std::vector<TimeHistory>& runs);

}  // namespace forkbench

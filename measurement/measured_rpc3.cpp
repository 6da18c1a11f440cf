#include "measurement/measured_rpc3.h"

#include "common/errors.h"
#include "loads/rpc3.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace forkbench {

namespace {

/// Relative tolerance on DELTA_T: the header keeps it as text, seven digits or so (2048 Hz is
/// 4.882813E-04 s in many files); anything further off is another rate.
constexpr double kDeltaTTolerance = 1e-6;

/// The only unit test.json's `units` accepts; an RPC III header must say so per channel
/// (a rig file in g read as m/s^2 would be wrong by 9.81 with no other sign).
const char* const kAccelerationUnit = "m/s^2";

std::string testJson(const TestDefinition& test) {
    return (fs::path(test.folder) / "test.json").string();
}

void checkRate(const std::string& path, double deltaT_s, const TestDefinition& test) {
    const double expected_s = 1.0 / test.sample_rate_hz;
    if (std::abs(deltaT_s * test.sample_rate_hz - 1.0) <= kDeltaTTolerance) return;
    std::ostringstream msg;
    msg << path << ": DELTA_T: " << deltaT_s << " s (" << 1.0 / deltaT_s << " Hz), expected 1 / sample_rate_hz = "
        << expected_s << " s (" << test.sample_rate_hz << " Hz in " << testJson(test)
        << "); runs at another rate are not resampled: resample the file to " << test.sample_rate_hz << " Hz";
    throw InputError(msg.str());
}

/// The file's samples per channel against the record length: at least the record, and at most
/// the padding of its last frame beyond it.
void checkLength(const std::string& path, std::size_t samples, std::size_t pointsPerFrame, const TestDefinition& test) {
    const std::size_t expected = test.sampleCount();
    if (samples >= expected && samples - expected < pointsPerFrame) return;
    std::ostringstream msg;
    msg << path << ": FRAMES x PTS_PER_FRAME: " << samples << " samples per channel, expected "
        << (samples < expected ? "at least " : "fewer than ") << (samples < expected ? expected : expected + pointsPerFrame)
        << " for the record of " << expected << " samples (record_length_s " << test.record_length_s
        << " x sample_rate_hz " << test.sample_rate_hz << " in " << testJson(test)
        << ") padded to whole frames of " << pointsPerFrame;
    throw InputError(msg.str());
}

void checkUnits(const std::string& path, const TimeHistory& h) {
    for (std::size_t i = 0; i < h.channels.size(); ++i) {
        const Channel& c = h.channels[i];
        if (c.unit == kAccelerationUnit) continue;
        throw InputError(path + ": UNITS.CHAN_" + std::to_string(i + 1) + " (channel \"" + c.name + "\"): " +
                         (c.unit.empty() ? std::string("no unit") : "unit \"" + c.unit + "\"") + ", expected \"" +
                         kAccelerationUnit + "\" (the unit of every measured channel)");
    }
}

}  // namespace

bool isRpc3RunFile(const std::string& path) {
    return fs::path(path).extension() == ".rsp";
}

TimeHistory readMeasuredRpc3Samples(const std::string& path, const TestDefinition& test) {
    Rpc3Record record = readRpc3Record(path);
    TimeHistory& h = record.history;
    checkRate(path, record.deltaT_s, test);
    checkLength(path, h.sampleCount(), record.pointsPerFrame, test);
    checkUnits(path, h);
    // Drop the last frame's padding, and put the samples on the test's own time base: DELTA_T
    // agrees with it to the digits the header keeps, and k / rate is what a CSV run holds.
    const std::size_t n = test.sampleCount();
    h.time_s.resize(n);
    for (std::size_t k = 0; k < n; ++k) h.time_s[k] = static_cast<double>(k) / test.sample_rate_hz;
    for (Channel& c : h.channels) c.values.resize(n);
    return h;
}

}  // namespace forkbench

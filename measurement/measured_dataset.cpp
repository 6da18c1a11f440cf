#include "measurement/measured_dataset.h"

#include "common/errors.h"
#include "common/message_text.h"
#include "measurement/measured_rpc3.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace forkbench {

namespace {

std::string headerCell(const std::string& path, std::size_t columnIndex, const std::string& name) {
    return path + ": line 1, column " + std::to_string(columnIndex + 1) + " (\"" + name + "\")";
}

/// Where a measured file names its channels, for messages: a CSV's header line (time_s is
/// column 1) or an RPC III header's DESC.CHAN_n entries.
struct ChannelSource {
    std::string file;
    bool rpc3 = false;

    explicit ChannelSource(const std::string& path) : file(path), rpc3(isRpc3RunFile(path)) {}
    std::string header() const { return file + (rpc3 ? ": RPC III header" : ": line 1"); }
    std::string channel(std::size_t index, const std::string& name) const {
        return rpc3 ? file + ": DESC.CHAN_" + std::to_string(index + 1) + " (\"" + name + "\")"
                    : headerCell(file, index + 1, name);
    }
    const char* noun() const { return rpc3 ? "channel" : "column"; }
};

/// The header: every column a listed sensor's _ax/_ay/_az in m/s^2; every sensor with x and z.
void checkColumns(const ChannelSource& source, const TimeHistory& h, const TestDefinition& test) {
    const std::set<std::string> sensors(test.sensors.begin(), test.sensors.end());
    std::set<std::string> names;
    for (std::size_t i = 0; i < h.channels.size(); ++i) {
        const Channel& c = h.channels[i];
        const std::string where = source.channel(i, c.name);
        const auto us = c.name.rfind("_a");
        const bool wellFormed = us != std::string::npos && us + 3 == c.name.size() &&
                                std::string("xyz").find(c.name.back()) != std::string::npos;
        if (!wellFormed)
            throw InputError(where + ": " + source.noun() +
                             " name is not of the form <SENSOR>_ax, <SENSOR>_ay or <SENSOR>_az");
        const std::string sensor = c.name.substr(0, us);
        if (!sensors.count(sensor))
            throw InputError(where + ": sensor \"" + sensor + "\" is not listed in " +
                             (fs::path(test.folder) / "test.json").string() + " \"sensors\"");
        if (!c.unit.empty() && c.unit != "m/s^2")
            throw InputError(where + ": unit \"" + c.unit + "\" is not supported (only m/s^2)");
        // The CSV reader already refuses a repeated column; an RPC III header is not checked.
        if (!names.insert(c.name).second)
            throw InputError(where + ": " + source.noun() + " name repeats an earlier one");
    }
    for (const auto& s : test.sensors)
        for (const char* axis : {"_ax", "_az"})
            if (!names.count(s + axis))
                throw InputError(source.header() + ": sensor \"" + s + "\" has no \"" + s + axis + "\" " +
                                 source.noun() + " (x and z are required for every listed sensor)");
    if (!test.channels.empty()) {
        const std::set<std::string> declared(test.channels.begin(), test.channels.end());
        for (std::size_t i = 0; i < h.channels.size(); ++i)
            if (!declared.count(h.channels[i].name))
                throw InputError(source.channel(i, h.channels[i].name) + ": " + source.noun() +
                                 " is not among the \"channels\" declared in test.json (" +
                                 joinForMessage(test.channels) + ")");
        for (const auto& d : test.channels)
            if (!names.count(d))
                throw InputError(source.header() + ": " + source.noun() + " \"" + d +
                                 "\" declared in test.json \"channels\" is missing");
    }
}

void checkTimeBase(const std::string& path, const TimeHistory& h, const TestDefinition& test) {
    const std::size_t expected = test.sampleCount();
    const std::size_t rows = h.sampleCount();
    if (rows != expected) {
        std::ostringstream msg;
        if (rows > expected)
            msg << path << ": line " << expected + 2 << ": " << rows << " data rows, expected "
                << expected;
        else
            msg << path << ": line " << rows + 1 << ": the file ends after " << rows
                << " data rows, expected " << expected;
        msg << " (record_length_s " << test.record_length_s << " x sample_rate_hz "
            << test.sample_rate_hz << ")";
        throw InputError(msg.str());
    }
    const double step = 1.0 / test.sample_rate_hz;
    // Times are written with limited digits: allow a hundredth of a step.
    const double tolerance = 0.01 * step;
    if (std::abs(h.time_s[0]) > tolerance) {
        std::ostringstream msg;
        msg << path << ": line 2, column time_s: the record starts at " << h.time_s[0]
            << " s, expected 0 s";
        throw InputError(msg.str());
    }
    // readTimeHistoryCsv already checked uniformity against the first step; check that step.
    for (std::size_t k : {std::size_t{1}, rows - 1}) {
        const double ideal = static_cast<double>(k) * step;
        if (std::abs(h.time_s[k] - ideal) > tolerance) {
            std::ostringstream msg;
            msg << path << ": line " << k + 2 << ", column time_s: time " << h.time_s[k]
                << " s, expected " << ideal << " s for the step 1 / sample_rate_hz = " << step << " s";
            throw InputError(msg.str());
        }
    }
}

/// run_<digits><suffix> -> number, or -1.
long parseRunNumber(const std::string& name, const std::string& suffix) {
    const std::string prefix = "run_";
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return -1;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stol(digits);
}

/// The run files of one format: run_<number>.csv, or run_<number>.rsp (RPC III). A folder
/// holding both is refused rather than merged: which file is run 3 would be a guess.
std::vector<std::string> findRunFiles(const std::string& folder, const TestDefinition& test) {
    const fs::path dir = fs::path(folder) / "runs";
    std::map<long, std::string> numbered;
    std::string csvExample, rspExample;
    if (fs::is_directory(dir)) {
        std::vector<fs::path> entries;
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file()) entries.push_back(entry.path());
        std::sort(entries.begin(), entries.end());  // the messages name the same files every time
        for (const auto& file : entries) {
            const std::string suffix = file.extension().string();
            if (suffix != ".csv" && suffix != ".rsp") continue;
            (suffix == ".csv" ? csvExample : rspExample) = file.filename().string();
            if (!csvExample.empty() && !rspExample.empty())
                throw InputError(dir.string() + ": holds both CSV (" + csvExample + ") and RPC III (" + rspExample +
                                 ") run files; the runs of a dataset must all be run_NN.csv or all run_NN.rsp");
            const long number = parseRunNumber(file.filename().string(), suffix);
            if (number < 1)
                throw InputError(file.string() + ": not a run file name (expected run_01" + suffix + ", run_02" +
                                 suffix + ", ...)");
            if (!numbered.emplace(number, file.string()).second)
                throw InputError(file.string() + ": run " + std::to_string(number) +
                                 " is present twice (" + numbered[number] + ")");
        }
    } else if (test.runs > 0) {
        throw InputError(dir.string() + ": folder is missing (test.json declares " +
                         std::to_string(test.runs) + " runs)");
    }
    long expected = 1;
    for (const auto& [number, path] : numbered) {
        if (number != expected)
            throw InputError(dir.string() + ": run " + std::to_string(expected) +
                             " is missing (found " + fs::path(path).filename().string() + ")");
        ++expected;
    }
    if (test.runs >= 0 && static_cast<long>(numbered.size()) != test.runs)
        throw InputError((fs::path(folder) / "test.json").string() + ": runs: value " +
                         std::to_string(test.runs) + " does not match the " +
                         std::to_string(numbered.size()) + " run files in " + dir.string());
    std::vector<std::string> files;
    for (const auto& entry : numbered) files.push_back(entry.second);
    return files;
}

TimeHistory checkedMeasuredCsv(const std::string& path, TimeHistory h, const TestDefinition& test) {
    checkColumns(ChannelSource(path), h, test);
    checkTimeBase(path, h, test);
    for (auto& c : h.channels) c.unit = "m/s^2";
    return h;
}

}  // namespace

TimeHistory readMeasuredCsv(const std::string& path, const TestDefinition& test) {
    return checkedMeasuredCsv(path, readTimeHistoryCsv(path), test);
}

TimeHistory readMeasuredCsv(std::istream& in, const std::string& file, const TestDefinition& test) {
    return checkedMeasuredCsv(file, readTimeHistoryCsv(in, file), test);
}

TimeHistory readMeasuredRun(const std::string& path, const TestDefinition& test) {
    if (!isRpc3RunFile(path)) return readMeasuredCsv(path, test);
    TimeHistory h = readMeasuredRpc3Samples(path, test);
    checkColumns(ChannelSource(path), h, test);
    return h;
}

MeasuredDataset readMeasuredDataset(const std::string& folder) {
    MeasuredDataset data;
    data.test = readTestDefinition(folder);
    requireBumpTest(data.test, "reading measured runs (features, calibration, diagnosis)");
    data.average = readMeasuredCsv((fs::path(folder) / "average.csv").string(), data.test);
    data.runFiles = findRunFiles(folder, data.test);
    for (const auto& file : data.runFiles) {
        TimeHistory run = readMeasuredRun(file, data.test);
        const ChannelSource source(file);
        for (std::size_t i = 0; i < data.average.channels.size(); ++i)
            if (!run.find(data.average.channels[i].name))
                throw InputError(source.header() + ": " + source.noun() + " \"" + data.average.channels[i].name +
                                 "\" of average.csv is missing");
        for (std::size_t i = 0; i < run.channels.size(); ++i)
            if (!data.average.find(run.channels[i].name))
                throw InputError(source.channel(i, run.channels[i].name) + ": " + source.noun() +
                                 " is not in average.csv");
        data.runs.push_back(std::move(run));
    }
    return data;
}

RunRepeatability calcRunRepeatability(const std::vector<TimeHistory>& runs) {
    if (runs.size() < 2)
        throw InputError("run repeatability needs at least two runs, got " + std::to_string(runs.size()));
    const TimeHistory& first = runs.front();
    const std::size_t n = first.sampleCount();
    for (std::size_t r = 1; r < runs.size(); ++r)
        if (runs[r].sampleCount() != n)
            throw InputError("run repeatability: run " + std::to_string(r + 1) + " has " +
                             std::to_string(runs[r].sampleCount()) + " samples, run 1 has " + std::to_string(n));
    RunRepeatability out;
    out.stdDev_mps2.time_s = first.time_s;
    const double count = static_cast<double>(runs.size());
    for (const Channel& c : first.channels) {
        std::vector<const std::vector<double>*> series;
        for (const auto& run : runs) series.push_back(&run.get(c.name).values);
        Channel& sd = out.stdDev_mps2.add(c.name, c.unit);
        sd.values.resize(n);
        double sumVar = 0, sumMean2 = 0;
        for (std::size_t k = 0; k < n; ++k) {
            double mean = 0;
            for (const auto* s : series) mean += (*s)[k];
            mean /= count;
            double var = 0;
            for (const auto* s : series) var += ((*s)[k] - mean) * ((*s)[k] - mean);
            var /= count - 1;
            sd.values[k] = std::sqrt(var);
            sumVar += var;
            sumMean2 += mean * mean;
        }
        out.channels.push_back({c.name, std::sqrt(sumVar / static_cast<double>(n)),
                                std::sqrt(sumMean2 / static_cast<double>(n))});
    }
    return out;
}

}  // namespace forkbench

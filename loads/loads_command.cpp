#include "loads/loads_command.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "common/output_folder.h"
#include "loads/durability_csv.h"
#include "loads/rpc3.h"
#include "loads/time_history.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

namespace forkbench {

namespace {

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t");
    if (begin == std::string::npos) return "";
    return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        items.push_back(trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) return items;
        start = comma + 1;
    }
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

bool readNumber(const std::string& text, double& value) {
    const std::string t = trim(text);
    const char* begin = t.data();
    if (!t.empty() && t[0] == '+') ++begin;
    const char* end = t.data() + t.size();
    const auto r = std::from_chars(begin, end, value);
    return begin != end && r.ec == std::errc() && r.ptr == end && std::isfinite(value);
}

double parsePositive(const std::string& option, const std::string& text) {
    double v = 0;
    if (!readNumber(text, v) || v <= 0)
        throw InputError(option + ": expected a positive number, got " + quoted(text));
    return v;
}

std::size_t parseCount(const std::string& option, const std::string& text, std::size_t lowest, std::size_t highest) {
    const std::string t = trim(text);
    unsigned long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v < lowest || v > highest)
        throw InputError(option + ": expected a whole number from " + std::to_string(lowest) + " to " +
                         std::to_string(highest) + ", got " + quoted(text));
    return static_cast<std::size_t>(v);
}

HysteresisGate parseHysteresis(const std::string& text) {
    const std::string t = trim(text);
    const bool relative = !t.empty() && t.back() == '%';
    double v = 0;
    if (!readNumber(relative ? t.substr(0, t.size() - 1) : t, v) || v < 0 || (relative && v > 100))
        throw InputError("--hysteresis: expected a number >= 0 (in the channel's unit) or a percentage of "
                         "each channel's range from 0% to 100%, got " + quoted(text));
    return relative ? HysteresisGate{v / 100.0, true} : HysteresisGate{v, false};
}

std::vector<const Channel*> selectChannels(const TimeHistory& history, const LoadsCommandArguments& a) {
    std::vector<const Channel*> chosen;
    if (!a.channelsGiven) {
        for (const Channel& c : history.channels) chosen.push_back(&c);
        if (chosen.empty()) throw InputError(a.input + ": no channels besides time_s");
        return chosen;
    }
    for (const std::string& name : parseChannelList(a.channels)) {
        const Channel* c = history.find(name);
        if (!c) {
            std::string available;
            for (const Channel& ch : history.channels) available += (available.empty() ? "" : ", ") + ch.name;
            throw InputError(a.input + ": --channels: no channel named " + quoted(name) + " (available: " +
                             available + ")");
        }
        chosen.push_back(c);
    }
    return chosen;
}

}  // namespace

std::vector<std::string> parseChannelList(const std::string& text) {
    std::vector<std::string> names = splitList(text);
    std::set<std::string> seen;
    for (const std::string& n : names) {
        if (n.empty()) throw InputError("--channels: empty channel name in " + quoted(text));
        if (!seen.insert(n).second) throw InputError("--channels: channel " + quoted(n) + " given twice");
    }
    return names;
}

DurabilitySettings parseDurabilitySettings(const LoadsCommandArguments& a) {
    DurabilitySettings s;
    s.snExponents.clear();
    std::set<double> seen;
    for (const std::string& item : splitList(a.snExponents)) {
        double m = 0;
        if (!readNumber(item, m) || m <= 0)
            throw InputError("--sn-exponents: expected positive numbers separated by commas, got " +
                             quoted(item) + " in " + quoted(a.snExponents));
        if (!seen.insert(m).second) throw InputError("--sn-exponents: exponent " + quoted(item) + " given twice");
        s.snExponents.push_back(m);
    }
    s.equivalentCycles = parsePositive("--n-eq", a.equivalentCycles);
    s.hysteresis = parseHysteresis(a.hysteresis);
    if (a.residue == "half") s.residue = ResidueMethod::Half;
    else if (a.residue == "repeated") s.residue = ResidueMethod::Repeated;
    else throw InputError("--residue: expected \"half\" or \"repeated\", got " + quoted(a.residue));
    if (a.basquinGiven) {
        const std::vector<std::string> parts = splitList(a.basquin);
        double v[3] = {0, 0, 0};
        if (parts.size() != 3 || !readNumber(parts[0], v[0]) || !readNumber(parts[1], v[1]) ||
            !readNumber(parts[2], v[2]) || v[0] <= 0 || v[1] <= 0 || v[2] <= 0)
            throw InputError("--basquin: expected S_REF,N_REF,K (three positive numbers: reference range, "
                             "cycles to failure at it, S-N exponent), got " + quoted(a.basquin));
        s.basquin = BasquinCurve(v[0], v[1], v[2]);
    }
    s.matrixBins = parseCount("--bins", a.bins, 1, 1000);
    s.levelCount = parseCount("--levels", a.levels, 1, 100000);
    s.peakCount = parseCount("--peaks", a.peaks, 1, 100000);
    return s;
}

std::string runLoadsCommand(const LoadsCommandArguments& a) {
    const DurabilitySettings settings = parseDurabilitySettings(a);
    if (a.channelsGiven) parseChannelList(a.channels);
    if (trim(a.input).empty()) throw InputError("--input: a CSV file is required");
    if (trim(a.out).empty()) throw InputError("--out: the output folder must not be empty");

    CsvReadOptions csv;
    csv.defaultUnit = "m/s^2";  // docs/data-format.md: bare acceleration columns are in m/s^2
    const TimeHistory history = readTimeHistoryCsv(a.input, csv);
    const std::vector<const Channel*> chosen = selectChannels(history, a);

    std::vector<ChannelDurability> results;
    double cycleCount = 0;
    for (const Channel* c : chosen) {
        results.push_back(analyseChannel(*c, settings));
        cycleCount += sumCycleCounts(results.back().cycles);
    }

    const std::string stem = std::filesystem::path(a.input).stem().string();
    std::string rpcBytes;
    if (a.rpc) {
        TimeHistory exported;
        exported.time_s = history.time_s;
        for (const Channel* c : chosen) exported.channels.push_back(*c);
        rpcBytes = encodeRpc3TimeHistory(exported);
    }

    std::vector<std::pair<std::string, std::string>> files = {
        {"rainflow.csv", formatRainflowCsv(results)},
        {"del.csv", formatDelCsv(results, settings)},
        {"peaks.csv", formatPeaksCsv(results, history.time_s)},
        {"range_mean.csv", formatRangeMeanCsv(results)},
        {"level_crossings.csv", formatLevelCrossingsCsv(results)},
    };
    if (settings.basquin) files.emplace_back("damage.csv", formatDamageCsv(results));
    if (a.rpc) files.emplace_back(stem + ".rsp", std::move(rpcBytes));

    const OutputFolderLock lock(a.out, "loads");
    // Every result of an earlier run goes, so a damage.csv or an .rsp that this run's options
    // do not ask for cannot be taken for this run's.
    removeEarlierResults(a.out, {"rainflow.csv", "del.csv", "peaks.csv", "range_mean.csv", "level_crossings.csv",
                                 "damage.csv"});
    removeEarlierResultsWithExtension(a.out, ".rsp");
    std::string written;
    for (const auto& [name, content] : files) {
        writeFileAtomically((std::filesystem::path(a.out) / name).string(), content);
        written += (written.empty() ? "" : ", ") + name;
    }
    return "loads: " + std::to_string(results.size()) + " channel(s) x " + std::to_string(history.sampleCount()) +
           " samples, " + formatNumber(cycleCount) + " rainflow cycles (residue " +
           residueMethodName(settings.residue) + "); wrote " + written + " to " + a.out;
}

}  // namespace forkbench

#include "reports/load_case_inputs.h"

#include "common/errors.h"
#include "common/name_suffix.h"

#include <filesystem>

namespace forkbench {

namespace fs = std::filesystem;

namespace {

std::string withoutTail(const std::string& s, std::size_t tail) { return s.substr(0, s.size() - tail); }

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

}  // namespace

LoadCaseChannels findLoadCaseChannels(const TimeHistory& history) {
    LoadCaseChannels names;
    for (const Channel& c : history.channels) {
        const std::string& n = c.name;
        if (n.rfind("hub_", 0) == 0 && hasNameSuffix(n, "_Fz")) {
            names.stations.push_back(n.substr(4, n.size() - 7));
        } else if (hasNameSuffix(n, "_T") && c.unit == "N") {
            names.chains.push_back(withoutTail(n, 2));
        } else if (hasNameSuffix(n, "_F") && c.unit == "N" && n.rfind("tyre_", 0) != 0 && !hasNameSuffix(n, "_stop_F") &&
                   !hasNameSuffix(n, "_friction_F")) {  // the lift's end stops and roller friction
            const std::string cylinder = withoutTail(n, 2);
            const bool hydraulic = history.find(cylinder + "_p") && history.find(cylinder + "_x");
            (hydraulic ? names.liftCylinders : names.heldCylinders).push_back(cylinder);
        }
    }
    names.lift = history.find("carriage_lift_m") != nullptr;
    return names;
}

bool isSimulateFolder(const std::string& folder) {
    const fs::path f(folder);
    return !isFile(f / "run.json") && isFile(f / "summary.json") && isFile(f / "loads.csv");
}

LoadCaseInputs readLoadCaseInputs(const std::string& folder) {
    LoadCaseInputs in;
    in.folder = folder;
    in.run = readSimulatedRun(folder, true);
    const std::string summary = (fs::path(folder) / "summary.json").string();
    in.kind = "bump";
    if (const auto it = in.run.summary.find("kind"); it != in.run.summary.end()) {
        if (!it->is_string())
            throw InputError(summary + ": kind: expected one of \"bump\", \"braking\", \"lift_cycle\"");
        in.kind = it->get<std::string>();
    }
    if (in.kind != "bump" && in.kind != "braking" && in.kind != "lift_cycle")
        throw InputError(summary + ": kind: expected one of \"bump\", \"braking\", \"lift_cycle\", got \"" + in.kind +
                         "\"");
    for (const char* key : {"vehicle", "test"})
        if (!in.run.summary.contains(key) || !in.run.summary[key].is_string())
            throw InputError(summary + ": " + key + ": expected the " + key + "'s name (a string)");
    const fs::path motion = fs::path(folder) / "motion.csv";
    if (isFile(motion)) in.motion = readTimeHistoryCsv(motion.string());
    if (in.kind == "braking" && !in.motion)
        throw InputError(motion.string() + ": not found (a braking run's speed, distance and deceleration)");
    in.names = findLoadCaseChannels(*in.run.loads);
    if (in.names.stations.empty())
        throw InputError((fs::path(folder) / "loads.csv").string() + ": no hub_<station>_Fz channel");
    return in;
}

}  // namespace forkbench

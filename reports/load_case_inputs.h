#pragma once
/// What a load-case report shows, read from one simulate folder of any test kind (bump,
/// braking, lift_cycle; docs/interface.md 3): summary.json, loads.csv, channels.csv and a
/// braking run's motion.csv. No measurement and no run.json: the report of a load case the
/// rig has not driven yet.
#include "reports/report_inputs.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// The mechanism channels of loads.csv, found by their documented names (docs/interface.md 3.3).
struct LoadCaseChannels {
    std::vector<std::string> stations;       ///< S of every hub_S_Fz
    std::vector<std::string> liftCylinders;  ///< N of every N_F that has N_p and N_x beside it
    std::vector<std::string> heldCylinders;  ///< N of every other N_F but the lift's stops and friction: the tilt cylinders
    std::vector<std::string> chains;         ///< N of every N_T
    bool lift = false;                       ///< carriage_lift_m is present: the lift ran
};

struct LoadCaseInputs {
    std::string folder;
    SimulatedRun run;                   ///< loads.csv required
    std::optional<TimeHistory> motion;  ///< motion.csv (braking runs)
    std::string kind;                   ///< summary.json's kind ("bump" when absent)
    LoadCaseChannels names;
};

/// True when `folder` holds a simulate step's files (summary.json and loads.csv) and no run.json.
bool isSimulateFolder(const std::string& folder);

/// @throws InputError naming the missing or malformed file.
LoadCaseInputs readLoadCaseInputs(const std::string& folder);

/// The channel names of `history` by the patterns above.
LoadCaseChannels findLoadCaseChannels(const TimeHistory& history);

}  // namespace forkbench

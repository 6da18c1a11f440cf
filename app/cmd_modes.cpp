#include "app/cli_options.h"
#include "app/commands.h"
#include "common/file_output.h"
#include "common/output_folder.h"
#include "reports/simulation_outputs.h"

#include <iostream>
#include <memory>

namespace forkbench::app {

namespace {
struct ModesArgs {
    std::string vehicle, out = "forkbench-out/modes";
};

int runModes(const ModesArgs& a) {
    const VehicleSpec vehicle = readVehicleSpec(a.vehicle);
    const OutputFolderLock lock(a.out, "modes");
    removeEarlierResults(a.out, {"modes.json"});
    const std::vector<Mode> modes = calcVehicleModes(vehicle);
    writeJsonFile(a.out + "/modes.json", nlohmann::json{{"modes", makeModesJson(modes, true)}});
    std::cout << "modes: " << vehicle.name << ":";
    for (const auto& m : modes)
        if (m.label != "other") std::cout << " " << m.label << " " << m.frequency_hz << " Hz";
    std::size_t below = 0;
    for (const auto& m : modes) below += m.frequency_hz < 30.0;
    // Above the cut-off only the mast's labelled modes are kept.
    std::cout << " (" << below << " modes below 30 Hz" << (below < modes.size() ? ", and the mast's modes above" : "")
              << ") -> "
              << a.out << "/modes.json\n";
    return 0;
}
}  // namespace

void addModesCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<ModesArgs>();
    CLI::App* cmd = root.add_subcommand(
        "modes", "Static equilibrium and linearised modes below 30 Hz (and the mast's labelled modes wherever they "
                 "lie): damped and undamped frequency, damping ratio, shape (hub vertical motion, chassis heave, "
                 "roll, pitch, a tilting mast's tilt and sway, a running lift's slides) and label (bounce, pitch, "
                 "roll, mast_tilt, mast_lateral, mast_lift, other; only a resonance, damped below 1/sqrt(2) of "
                 "critical, takes one). Writes modes.json.");
    addVehicleOption(*cmd, args->vehicle);
    addOutFolderOption(*cmd, args->out);
    cmd->callback([args, &action] { action = [args] { return runModes(*args); }; });
}

}  // namespace forkbench::app

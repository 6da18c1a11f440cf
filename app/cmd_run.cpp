#include "app/cli_options.h"
#include "app/commands.h"
#include "reports/run_job.h"

#include <iostream>
#include <memory>
#include "forkbench_revision.h"

namespace forkbench::app {

void addRunCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<RunJobArguments>();
    CLI::App* cmd = root.add_subcommand(
        "run",
        "The main job on one vehicle and one measured dataset (by default the bundled Traigo 80 over the 33 mm bump "
        "at 11 km/h): simulate/, loads/ (on simulate/loads.csv), calibrate/ (the calibrate command's defaults), "
        "simulate-calibrated/ (the calibrated vehicle over the same test), diagnose/ (the diagnose command's "
        "defaults, full mode), run.json (inputs with SHA-256, forkbench version and git revision, steps) and "
        "report.pdf with report_data/. Calibrate and diagnose use every core. A step whose computation fails is "
        "marked failed in run.json and in the report, the other steps still run, and the exit code is 1. Previous "
        "results in the run folder are removed first. Default paths are relative to the working directory (the "
        "repository root), else found in the installation's share/forkbench.");
    addVehicleOption(*cmd, args->vehicle, Presence::defaulted);
    addTestOption(*cmd, args->test, Presence::defaulted);
    addOutFolderOption(*cmd, args->out, "run folder");
    cmd->callback([args, &action] {
        action = [args] {
            RunJobArguments a = *args;
            a.forkbenchVersion = FORKBENCH_VERSION;
            a.gitRevision = FORKBENCH_GIT_REVISION;
            a.progress = [](const std::string& m) { std::cerr << "run: " << m << "\n"; };
            const RunJobResult r = runMainJob(a);
            std::cout << r.summary << "\n";
            for (const auto& f : r.failures) std::cerr << "forkbench: computation failed: " << f << "\n";
            return r.failures.empty() ? 0 : 1;
        };
    });
}

}  // namespace forkbench::app

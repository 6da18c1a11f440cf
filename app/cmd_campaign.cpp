#include "app/cli_options.h"
#include "app/commands.h"
#include "campaign/campaign_run.h"

#include <iostream>
#include "forkbench_revision.h"
#include <memory>

namespace forkbench::app {

namespace {
int runCampaignCommand(CampaignOptions o) {
    o.progress = [](const std::string& m) { std::cerr << "campaign: " << m << "\n"; };
    o.generator = "forkbench " FORKBENCH_VERSION " (" FORKBENCH_GIT_REVISION ")";
    const CampaignSummary s = runCampaign(o);
    std::cout << "campaign: " << s.cases << " cases, " << s.failed << " failed"
              << (s.resumed ? ", " + std::to_string(s.resumed) + " from the earlier run" : "") << ", in " << s.wallTime_s
              << " s -> " << o.outFolder << "/campaign.csv\n";
    return s.failed ? 1 : 0;  // the table is complete either way
}
}  // namespace

void addCampaignCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<CampaignOptions>();
    CLI::App* cmd = root.add_subcommand(
        "campaign",
        "Many bump runs from one plan (JSON): a list of cases (vehicle, test, swapped vehicle sections, overrides of "
        "calibration parameters and of speed_kmh / obstacle.height_m) or a design over named parameters (full grid, "
        "Latin hypercube, Sobol, or Saltelli's design for Sobol sensitivity indices: sensitivity.json and "
        "sensitivity.pdf). Every case writes its own folder under cases/ (the simulate outputs, case.json, "
        "result.json) and one row of campaign.csv (inputs, pk1, pk2, pitch and bounce lines, hub peak, front "
        "lift-off, hub DEL, status). Exit 0 when every case ran, 1 when any failed (the table is still complete), 2 "
        "for a bad plan.");
    lookUpBundledData(cmd->add_option("--plan", args->planFile, "campaign plan (JSON; data/campaigns/*.json)")
                          ->required()
                          ->check(CLI::ExistingFile));
    addOutFolderOption(*cmd, args->outFolder);
    addJobsOption(*cmd, args->jobs, "threads: cases run in parallel");
    addResumeFlag(*cmd, args->resume, "the cases' result.json");
    cmd->callback([args, &action] { action = [args] { return runCampaignCommand(*args); }; });
}

}  // namespace forkbench::app

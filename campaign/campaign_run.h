#pragma once
/// `forkbench campaign`: every case of a plan simulated on --jobs threads, each into its own
/// folder (the simulate outputs, case.json, result.json), and one table of all of them.
///
///   <out>/campaign.csv          one row per case in plan order: case, status (ok | failed),
///                               the inputs the plan varies, the results of the cases' one
///                               test kind (case_results.h; a plan mixing kinds is refused),
///                               message (why a case failed; commas replaced)
///   <out>/timing.json           wall time of the campaign and of each case
///   <out>/sensitivity.json      a Saltelli design's Sobol indices (sensitivity_output.h)
///   <out>/sensitivity.pdf       their bar charts (reports/sensitivity_report.h)
///   <out>/cases/<id>/           simulate's files for the kind (channels.csv, loads.csv,
///                               summary.json, timing.json; a braking run's motion.csv),
///                               case.json (the case's inputs), result.json (its row, written
///                               last: a case with one is finished)
///
/// Under `mpirun -np N` (N > 1) rank 0 hands the cases out to the other ranks
/// (remote_work.h), which simulate them on --jobs threads each; the table is the same.
///
/// A case that fails (a diverged run, a vehicle the bench cannot build) is a row with its
/// error, never a lost campaign. --resume keeps every finished case whose inputs are
/// unchanged and simulates the rest; the table is rewritten whole at the end, the same
/// whatever --jobs was and however often the campaign was interrupted.
#include <functional>
#include <string>

namespace forkbench {

struct CampaignOptions {
    std::string planFile;
    std::string outFolder = "forkbench-out/campaign";
    int jobs = 1;
    bool resume = false;
    std::string generator = "forkbench";  ///< sensitivity.pdf's footer
    std::function<void(const std::string&)> progress;
};

struct CampaignSummary {
    std::size_t cases = 0, failed = 0, resumed = 0;
    double wallTime_s = 0;
};

/// @throws InputError for a bad plan, before anything is written (exit 2).
CampaignSummary runCampaign(const CampaignOptions& options);

/// The worker ranks' task: one case of the plan (remote_work.h).
inline constexpr const char* kCampaignCaseTask = "campaign.case";
std::string runCampaignCaseTask(const std::string& context, const std::string& payload);

}  // namespace forkbench

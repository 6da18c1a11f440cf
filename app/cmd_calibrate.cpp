#include "app/cli_options.h"
#include "app/commands.h"
#include "calibration/calibration_run.h"
#include "calibration/calibration_settings.h"
#include "common/message_text.h"
#include "common/number_format.h"

#include <cmath>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace forkbench::app {

namespace {
/// The default signal channels, by role: "{reference}, {rear}, {chassis} (FL_az, RL_az,
/// CH_az for the study's layout)".
std::string defaultSignalChannels() {
    const std::vector<std::string> roles(std::begin(kCalibrationSettings.signalChannels),
                                         std::end(kCalibrationSettings.signalChannels));
    return joinForMessage(roles) + " (roles of the test: FL_az, RL_az, CH_az for the study's layout)";
}

int runCalibrate(CalibrationRunOptions run) {
    run.progress = [](const std::string& m) { std::cerr << "calibrate: " << m << "\n"; };
    const CalibrationRunSummary s = runCalibration(run);
    std::cout << "calibrate: " << s.algorithm << " / " << run.objective << ": pk1 " << formatSignificant(s.pk1Error_pct, 3)
              << " %, pk2 " << formatSignificant(s.pk2Error_pct, 3) << " %, pitch "
              << formatSignificant(s.pitchError_pct, 3) << " %";
    if (std::isfinite(s.bounceError_pct)) std::cout << ", bounce " << formatSignificant(s.bounceError_pct, 3) << " %";
    std::cout << " after " << s.evaluations << " evaluations (" << s.reused << " from history.csv) in "
              << formatSignificant(s.wallTime_s, 3) << " s";
    if (!s.failedTargets.empty()) {
        std::cout << "; FAILED on";
        for (const std::string& t : s.failedTargets) std::cout << " " << t;
    }
    if (!s.verdict.empty()) std::cout << "; " << s.verdict;
    std::cout << " -> " << run.outFolder << "\n";
    return 0;
}
}  // namespace

void addCalibrateCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<CalibrationRunOptions>();
    const CalibrationSettings& k = kCalibrationSettings;
    CLI::App* cmd = root.add_subcommand(
        "calibrate",
        "Model updating. Default objective record: least squares (Levenberg-Marquardt, Ceres Solver, parallel "
        "finite-difference Jacobian) of the reference, first rear hub and chassis vertical records (the test's "
        "roles; FL_az, RL_az and CH_az for the study's layout) low-passed at " +
            formatNumber(k.recordLowpass_hz) + " Hz and of pk1, pk2 and both body lines (band-pass mode phases, "
            "the damped-sine fit of the hub signals, on measured and simulated records alike), fitted on the odd "
            "runs and judged on the even runs, over the contact and hub terms of the spec and the vehicle file's "
            "own mass unknowns; 95 % intervals say which parameters the data fix. Objective published: the "
            "study's problem (eq. 3-4), minimise |pk1_measured - pk1_simulated| subject to the pitch frequency "
            "within " + formatNumber(k.pitchTolerance_pct) + " % and pk2 within " + formatNumber(k.pk2Tolerance_pct) +
            " % (the simulated pitch is the linearised mode; an infeasible result writes calibration.infeasible.json "
            "and exits 1). Every objective reports the held-out record before and after and says when the "
            "calibration made it worse. Writes calibration.json, history.csv (one row per finished evaluation), "
            "vehicle.calibrated.json, timing.json and resume.json.");
    addVehicleOption(*cmd, args->vehicleFile);
    addTestOption(*cmd, args->testFolder);
    addOutFolderOption(*cmd, args->outFolder);
    lookUpBundledData(cmd->add_option("--spec", args->specFile,
                                      "calibration spec (JSON); default: the bundled data/calibration/record.json for "
                                      "the record objective, data/calibration/published.json for the others"));
    cmd->add_option("--algorithm", args->algorithm,
                    "cobyla (NLopt COBYLA), auglag (NLopt AUGLAG + LD_MMA, finite-difference gradients), isres "
                    "(stochastic ranking evolution strategy, parallel generations), mlsl (multistart of COBYLA "
                    "searches from a low-discrepancy sample), ipopt (Ipopt, finite-difference gradients) for the "
                    "published and signal objectives; lm (Levenberg-Marquardt, Ceres Solver, parallel "
                    "finite-difference Jacobian) for the record objective. Default: lm for record, cobyla otherwise")
        ->check(CLI::IsMember({"lm", "cobyla", "auglag", "isres", "mlsl", "ipopt"}));
    cmd->add_option("--objective", args->objective,
                    "record (the default: least squares of the reference, first rear hub and chassis vertical records (FL_az, RL_az, CH_az for the study's layout) low-passed at " +
                        formatNumber(k.recordLowpass_hz) + " Hz and of pk1, pk2 and both body lines, fitted on the "
                        "odd runs and judged on the even runs), published (the study's pk1 objective) or signal (least squares of the spec's channels, " +
                        defaultSignalChannels() + " by default, against average.csv on [t_f - " +
                        formatNumber(-k.signalBeginAfterFrontImpact_s) + " s, t_r + " +
                        formatNumber(k.signalEndAfterRearImpact_s) +
                        " s]) with pk1 as a constraint too; the published constraints on pk2 and pitch hold for "
                        "both")
        ->capture_default_str()
        ->check(CLI::IsMember({"record", "published", "signal"}));
    addJobsOption(*cmd, args->jobs,
                  "threads for parallel evaluations (finite-difference gradients, ISRES generations, MLSL samples "
                  "and searches)");
    addMaxEvalsOption(*cmd, args->maxEvaluations, "evaluation budget (default: the spec's optimiser.max_evaluations)");
    addResumeFlag(*cmd, args->resume, "history.csv");
    cmd->callback([args, &action] { action = [args] { return runCalibrate(*args); }; });
}

}  // namespace forkbench::app

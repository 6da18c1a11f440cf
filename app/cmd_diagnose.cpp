#include "app/cli_options.h"
#include "app/commands.h"
#include "diagnosis/diagnosis_run.h"

#include <iostream>
#include <memory>

namespace forkbench::app {

namespace {
int runDiagnose(DiagnosisRunOptions run) {
    run.progress = [](const std::string& m) { std::cerr << "diagnose: " << m << "\n"; };
    const DiagnosisRunSummary s = runDiagnosis(run);
    std::cout << "diagnose: cause " << s.cause << ", held-out residual " << s.baselineHeldoutRms_mps2 << " -> "
              << s.extendedHeldoutRms_mps2 << " m/s^2 (gain " << s.gain_pct << " %), " << s.candidates
              << " candidates, " << s.evaluations << " evaluations in " << s.wallTime_s << " s -> " << run.outFolder
              << "\n";
    return 0;
}
}  // namespace

void addDiagnoseCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<DiagnosisRunOptions>();
    CLI::App* cmd = root.add_subcommand(
        "diagnose",
        "Diagnosis: align the runs on both impacts (cross-correlation; the rig aligns them on the front one only); "
        "calibrate the base model (ground-contact stiffness per axle, and damping per axle without --fast; every "
        "simulation at integrator accuracy 1e-5, or the vehicle file's if finer) by least "
        "squares of every channel against the odd runs, below 40 Hz sample by sample against their average, above "
        "it by the envelope of their energy in each octave up to the rig's low-pass (knocks and rattle are compared "
        "by energy, not phase; the octaves keep how sharp an impact is); turn "
        "its residuals into named symptoms (residual RMS, peak errors, high-frequency bursts after the impacts, "
        "free-fall plateaus, spectral lines no linearised mode explains, run-to-run scatter, impact timing "
        "scatter); calibrate every applicable extension of the catalogue with the same base parameters, "
        "warm-started from the base; measure each on the even runs, which no fit sees. The verdict is the "
        "extension with the lowest BIC on the held-out residual if it beats the base model's, gains at least 3 % "
        "and its reduction of the held-out runs' mean square residuals passes a paired one-sided t test at 5 % / "
        "(candidates) (Bonferroni); else none. The "
        "measured pitch frequency in the "
        "targets is the damped-sine fit of the band-passed hub signals. Writes diagnosis.json, "
        "vehicle.extended.json, timing.json, baseline/ and candidates/<id>/ (history.csv, calibration.json, "
        "vehicle.calibrated.json).");
    addVehicleOption(*cmd, args->vehicleFile);
    addTestOption(*cmd, args->testFolder);
    addOutFolderOption(*cmd, args->outFolder);
    addJobsOption(*cmd, args->jobs, "threads: candidates are calibrated in parallel");
    addMaxEvalsOption(*cmd, args->maxEvaluations, "evaluations per model (default 45, 24 with --fast); the base model's fit then takes half as many more from its best point with a 1 % first step");
    cmd->add_flag("--fast", args->fast,
                  "2.6 s record (holds the pk1 and pk2 windows), two base parameters, coarser tolerance, fewer "
                  "evaluations");
    addResumeFlag(*cmd, args->resume, "each model's history.csv");
    addExcitationOption(*cmd, args->excitation, "with imposed, tyre_liftoff is a candidate");
    cmd->callback([args, &action] { action = [args] { return runDiagnose(*args); }; });
}

}  // namespace forkbench::app

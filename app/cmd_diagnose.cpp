#include "app/commands.h"
#include "diagnosis/diagnosis_run.h"

#include <iostream>
#include <memory>

namespace forkbench::app {

namespace {
struct DiagnoseArgs {
    DiagnosisRunOptions run;
    int maxEvals = 0;
};

int runDiagnose(DiagnoseArgs a) {
    if (a.maxEvals != 0) a.run.maxEvaluations = a.maxEvals;
    a.run.progress = [](const std::string& m) { std::cerr << "diagnose: " << m << "\n"; };
    const DiagnosisRunSummary s = runDiagnosis(a.run);
    std::cout << "diagnose: cause " << s.cause << ", held-out residual " << s.baselineHeldoutRms_mps2 << " -> "
              << s.extendedHeldoutRms_mps2 << " m/s^2 (gain " << s.gain_pct << " %), " << s.candidates
              << " candidates, " << s.evaluations << " evaluations in " << s.wallTime_s << " s -> " << a.run.outFolder
              << "\n";
    return 0;
}
}  // namespace

void addDiagnoseCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<DiagnoseArgs>();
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
    cmd->add_option("--vehicle", args->run.vehicleFile, "vehicle file (data/vehicles/<truck>/vehicle.json)")->required();
    cmd->add_option("--test", args->run.testFolder, "measured dataset folder (test.json, average.csv, runs/)")
        ->required();
    cmd->add_option("--out", args->run.outFolder, "output folder")->capture_default_str();
    cmd->add_option("--jobs", args->run.jobs, "threads: candidates are calibrated in parallel; results do not depend on it")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--max-evals", args->maxEvals, "evaluations per model (default 45, 24 with --fast); the base model's fit then takes half as many more from its best point with a 1 % first step")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--fast", args->run.fast,
                  "2.6 s record (holds the pk1 and pk2 windows), two base parameters, coarser tolerance, fewer "
                  "evaluations");
    cmd->add_flag("--resume", args->run.resume,
                  "continue a killed run in the same --out: finished evaluations are read from each model's "
                  "history.csv, not repeated");
    cmd->add_option("--excitation", args->run.excitation,
                    "override the base model's excitation: contact (tyre contacts) or imposed (road profile imposed "
                    "on the wheels, no lift-off; then tyre_liftoff is a candidate)")
        ->check(CLI::IsMember({"contact", "imposed"}));
    cmd->callback([args, &action] { action = [args] { return runDiagnose(*args); }; });
}

}  // namespace forkbench::app

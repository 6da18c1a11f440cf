#include "app/cli_options.h"
#include "app/commands.h"
#include "measurement/band_split_residual.h"
#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_run.h"
#include "diagnosis/diagnosis_settings.h"
#include "common/number_format.h"

#include <iostream>
#include <memory>
#include <string>

namespace forkbench::app {

namespace {
constexpr const DiagnosisSettings& kS = kDiagnosisSettings;

/// As num, with the exponent unpadded: "1e-5", not "1e-05".
std::string shortNum(double x) {
    std::string text = numberText(x);
    const std::size_t e = text.find('e');
    if (e == std::string::npos) return text;
    std::size_t digits = e + 1;
    if (digits < text.size() && (text[digits] == '-' || text[digits] == '+')) ++digits;
    while (digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
    if (text[e + 1] == '+') text.erase(e + 1, 1);
    return text;
}

std::string polishText() {
    return kS.polishDivisor == 2 ? std::string("half as many") : "1/" + std::to_string(kS.polishDivisor) + " as many";
}

std::string diagnoseHelp() {
    return "Diagnosis: align the runs on both impacts (cross-correlation; the rig aligns them on the front one only); "
           "calibrate the base model (ground-contact stiffness per axle, and damping per axle without --fast; every "
           "simulation at integrator accuracy " + shortNum(kS.evaluationAccuracy) +
           ", or the vehicle file's if finer) by least squares of every channel against the odd runs, below " +
           numberText(BandSplitSettings{}.split_hz) +
           " Hz sample by sample against their average, above it by the envelope of their energy in each octave up "
           "to the rig's low-pass (knocks and rattle are compared by energy, not phase; the octaves keep how sharp "
           "an impact is); turn its residuals into named symptoms (residual RMS, peak errors, high-frequency bursts "
           "after the impacts, free-fall plateaus, spectral lines no linearised mode explains, run-to-run scatter, "
           "impact timing scatter); calibrate every applicable extension of the catalogue with the same base "
           "parameters, warm-started from the base; measure each on the even runs, which no fit sees. The verdict "
           "is the extension with the lowest BIC on the held-out residual if it beats the base model's, gains at "
           "least " + numberText(kS.minimumGain_pct) +
           " % and its reduction of the held-out runs' mean square residuals passes a paired one-sided t test at " +
           numberText(100 * kS.falseAlarm) +
           " % / (candidates) (Bonferroni); else none. The measured pitch frequency in the targets is the "
           "damped-sine fit of the band-passed hub signals. Writes diagnosis.json, vehicle.extended.json, "
           "timing.json, baseline/ and candidates/<id>/ (history.csv, calibration.json, vehicle.calibrated.json).";
}

std::string maxEvalsHelp() {
    const double firstStep_pct = 100 * kS.warmBaseUnit * CandidateFitOptions{}.initialStep;
    return "evaluations per model (default " + std::to_string(kS.fullEvaluations) + ", " +
           std::to_string(kS.fastEvaluations) + " with --fast); the base model's fit then takes " + polishText() +
           " more from its best point with a " + numberText(firstStep_pct) + " % first step";
}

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
    CLI::App* cmd = root.add_subcommand("diagnose", diagnoseHelp());
    addVehicleOption(*cmd, args->vehicleFile);
    addTestOption(*cmd, args->testFolder);
    addOutFolderOption(*cmd, args->outFolder);
    addJobsOption(*cmd, args->jobs, "threads: candidates are calibrated in parallel");
    addMaxEvalsOption(*cmd, args->maxEvaluations, maxEvalsHelp());
    cmd->add_flag("--fast", args->fast,
                  numberText(kS.fastRecord_s) +
                      " s record (holds the pk1 and pk2 windows), two base parameters, coarser tolerance, fewer "
                      "evaluations");
    addResumeFlag(*cmd, args->resume, "each model's history.csv");
    addExcitationOption(*cmd, args->excitation, "with imposed, tyre_liftoff is a candidate");
    cmd->callback([args, &action] { action = [args] { return runDiagnose(*args); }; });
}

}  // namespace forkbench::app

#pragma once
/// `forkbench diagnose` as a library call. The method, its reasons and its limits:
/// docs/design.md; its constants: diagnosis_settings.h.
///
/// 1. The base model is calibrated on the fit data (the odd runs' average; diagnosis_data.h)
///    over the base parameters of data/diagnosis/ (diagnosis_base_parameters.h).
/// 2. Its residuals become named symptoms (diagnosis_symptoms.h).
/// 3. Every extension of the catalogue that applies (ModelExtension::whyNotApplicable; none
///    the vehicle already has) is calibrated with the same base parameters, warm-started
///    from the base fit, after a screening at six levels per added parameter
///    (screeningDesign, diagnosis_candidate.h; the levels in diagnosis_settings.h) and the
///    parabolic refinement of its lines (screening_refinement.h). Candidates run in
///    parallel on --jobs threads; each is serial and deterministic, so the result does not
///    depend on --jobs.
/// 4. Every model is measured on the held-out data (the even runs), and the verdict follows
///    from the criterion, the held-out gain and the paired per-run test (diagnosis_verdict.h).
/// 5. Files: diagnosis.json, vehicle.extended.json, timing.json, baseline/ and
///    candidates/<id>/ (diagnosis_result.h; history.csv from the fit).
#include <functional>
#include <optional>
#include <string>

namespace forkbench {

struct DiagnosisRunOptions {
    std::string vehicleFile;
    std::string testFolder;
    std::string outFolder = "forkbench-out/diagnose";
    std::string excitation;   ///< empty: the vehicle file's; else "contact" or "imposed"
    int jobs = 1;
    std::optional<int> maxEvaluations;  ///< per model (base and each candidate)
    bool fast = false;
    bool resume = false;
    std::function<void(const std::string&)> progress;
};

struct DiagnosisRunSummary {
    std::string cause;        ///< extension id or "none"
    double gain_pct = 0;      ///< the verdict's held-out gain (0 for none)
    double baselineHeldoutRms_mps2 = 0, extendedHeldoutRms_mps2 = 0;
    int candidates = 0;
    int evaluations = 0;
    double wallTime_s = 0;
};

/// @throws InputError (exit 2) for bad inputs, ComputationError (exit 1) when the base model
/// cannot be simulated. Writes diagnosis.json only on success.
DiagnosisRunSummary runDiagnosis(const DiagnosisRunOptions& options);

}  // namespace forkbench

#pragma once
/// `forkbench diagnose` as a library call.
///
/// 1. The base model is calibrated on the fit data (the odd runs' average, every channel,
///    the diagnosis window; diagnosis_data.h) over a few base parameters: the ground-contact
///    stiffness per axle (--fast), plus the ground-contact damping per axle (full).
/// 2. Its residuals against the measured average become named symptoms (diagnosis_symptoms.h).
/// 3. Every extension of the catalogue that applies (tyre_liftoff only to a base model with
///    imposed excitation; none the vehicle already has) is calibrated together with the
///    same base parameters, warm-started from the calibrated base model with the extension
///    at its neutral values (so it fits at least as well as the base), after a screening of
///    the extension's typical effect and each parameter at four levels, at the warm start's
///    base values and at the vehicle file's (screeningDesign, diagnosis_candidate.h).
///    Candidates run in parallel on --jobs threads; each is serial and deterministic, so
///    the result does not depend on --jobs.
/// 4. Every model is measured on the held-out data (the even runs): the residual RMS on their
///    average, and per held-out run. The criterion is BIC on the held-out residual,
///      BIC = N ln(mean square) + k ln(N),
///    with k the fitted parameters and N the effective number of independent samples of the
///    base model's held-out residual (its correlation length per channel). The verdict is the
///    candidate with the lowest BIC if that is below the base model's, its held-out gain is
///    at least 3 % and the reduction of each held-out run's mean square residual passes a
///    paired, one-sided Student t test across the held-out runs (the run-to-run noise) at
///    5 % / (number of candidates); otherwise "none".
/// 5. Files: diagnosis.json, vehicle.extended.json (the vehicle file standalone, with the
///    calibrated base values and the verdict's extension, or none), timing.json,
///    baseline/ and candidates/<id>/ (history.csv, calibration.json, vehicle.calibrated.json).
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

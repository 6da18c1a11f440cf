#pragma once
/// The constants of the diagnosis method, each once, with its reason. The help text of
/// `forkbench diagnose`, the method description in diagnosis.json and the progress lines
/// are built from these values. The method itself: docs/design.md.
///
/// Lives elsewhere, with the code that uses it:
///   - the band split (40 Hz, octaves up to the rig's low-pass, the noise floor on the quiet
///     approach): BandSplitSettings and rigBandSplit,
///     band_split_residual.h;
///   - the base parameters: data/diagnosis/base-parameters*.json (diagnosis_base_parameters.h).

#include "common/number_format.h"

#include <array>
#include <string>

namespace forkbench {

struct DiagnosisSettings {
    /// The integrator accuracy of every simulation of the diagnosis (the vehicle file's, if
    /// finer). The fits compare records in their high band, where a variable-step
    /// integrator's step sequence shows: at 1e-4, changing a contact stiffness by 4e-10 of
    /// itself changed the fit residual by 2.6 %, as much as the effects to be found, so the
    /// optimisers chased that noise and the per-run test drowned in it. At 1e-5 the same
    /// scatter is 0.5 %, for about 15 % more steps. Calibrate and simulate keep the file's
    /// accuracy.
    double evaluationAccuracy = 1e-5;

    /// The smallest held-out gain named as a cause [% of the base model's residual RMS]. The
    /// per-run standard error only measures the runs' noise (they share the truck's
    /// systematic error), so a tiny gain can be "significant" and still explain nothing an
    /// engineer would act on: such a candidate is reported with its numbers, not named.
    double minimumGain_pct = 3.0;

    /// The family-wise false-alarm rate of the per-run test: every candidate is one more
    /// chance to find a gain in noise, so each is tested at falseAlarm / (candidates), one
    /// sided, with Student's t on the held-out runs (Bonferroni).
    double falseAlarm = 0.05;

    /// Evaluations per model (the base model and each candidate) without --max-evals: a
    /// budget, the run's time is about (1 + candidates) times this many simulations; --fast,
    /// with two base parameters on a shorter record, takes fewer.
    int fullEvaluations = 45;
    int fastEvaluations = 24;

    /// The base model's fit then takes maxEvaluations / polishDivisor more evaluations
    /// from its best point with a warm start's first step, so every candidate
    /// is compared with a base model at the floor of its valley (CandidateFitOptions).
    int polishDivisor = 2;

    /// COBYLA stops when its step in optimiser coordinates falls below this: 1e-3 in
    /// ln(x / x0) is 0.1 % of a log-scaled parameter; --fast stops at 1 %.
    double fullXTolerance = 1e-3;
    double fastXTolerance = 1e-2;

    /// A candidate's evaluation may take this many times the integrator steps of the base
    /// model's costliest one before it fails: play and stops legitimately cost a few times
    /// more, a model chattering at a stop hundreds of times more (it held a run up for
    /// minutes).
    long stepBudgetFactor = 10;

    /// The record --fast simulates [s]: it holds the pk1 and pk2 windows of the bundled
    /// tests. The full diagnosis's evaluations simulate up to the compared window's end and
    /// recordEndMargin_s (nothing later enters a fit: 2.38 s of the bundled test's 5 s); its
    /// held-out assessment simulates the whole record.
    double fastRecord_s = 2.6;

    /// The compared window closes this long after the rear impact [s] (or earlier at the end
    /// of the evaluated record), the same as the calibration's signal objective
    /// (data/calibration/published.json "end_after_rear_impact_s").
    double windowEndAfterRear_s = 0.8;

    /// The highest linearised mode each assessed model reports [Hz]: the spectral-line
    /// symptoms look for lines up to 60 Hz and call one explained within 10 % of a mode
    /// (diagnosis_symptoms.cpp), so modes up to 66 Hz matter.
    double maxModeFrequency_hz = 80.0;

    /// Evidence of a verdict: the channels it improves most on held-out data, and the base
    /// model's symptoms it explains (removes at least this fraction of).
    int evidenceChannels = 3;
    int evidenceSymptoms = 4;
    double explainedFraction = 0.5;

    /// A candidate's base parameters start at the base fit, which they need only follow, and
    /// the residual is sharp in them: the ground-contact stiffness sets when a lifted axle
    /// lands, and 5 % on it multiplied a candidate's residual mean square by 3 to 6 (its
    /// valley is about 2 % wide). At optimiser unit 1 (COBYLA's first step 0.5: 65 %) half
    /// of a candidate's evaluations went to such probes; at this unit the first step is 1 %,
    /// the extension's own parameters get those evaluations, and the base ones can still
    /// follow by 1 % per iteration. The base model's polish takes the same first step.
    double warmBaseUnit = 0.02;

    /// Where each added parameter is screened alone, as fractions of its optimiser range
    /// (log-scaled ones geometrically): where a parameter sets when a body lands, its valley
    /// is a tenth to a sixth of the range wide, so quartiles missed it; the middle is left
    /// out for the evaluations it costs. The measured cases: screeningDesign,
    /// diagnosis_candidate.h.
    std::array<double, 6> screeningLevels{0.125, 0.25, 0.375, 0.625, 0.75, 0.875};

    /// Passes of successive parabolic interpolation along each screened line before the
    /// local fit (screening_refinement.h): the first puts a point in a valley that lies
    /// between two levels, the second narrows it with the first's point in its bracket; a
    /// pass tries a line only where its parabola predicts a point better than the best so
    /// far, so it costs at most a few evaluations per candidate.
    int screeningRefinements = 2;

    /// The compared window opens this long before the front impact [s], so the rising edge
    /// of the first impact is compared whole (as the calibration's signal objective,
    /// calibration_settings.h), and closes at least this long before the end of the
    /// evaluated record [s], where the zero-phase filters' end effects live.
    double windowBeginBeforeFront_s = 0.05;
    double recordEndMargin_s = 0.05;

    /// The high-frequency burst symptom: the measured minus the simulated RMS in the band
    /// burstLow_hz .. burstHigh_hz (from the band split's 40 Hz, above every body mode, to
    /// below the rig's low-pass, 400 Hz in the bundled datasets; zero-phase, transitions of
    /// burstTransition_hz) over
    /// burstSpan_s after each impact, the time a knock or a rattle rings there before the
    /// band's energy falls to the run-up's level.
    double burstLow_hz = 40;
    double burstHigh_hz = 300;
    double burstTransition_hz = 10;
    double burstSpan_s = 0.15;

    /// The unexplained-spectral-line symptom: a local maximum of a measured channel's PSD
    /// between lineMin_hz (below it the record after the impact holds too few cycles) and
    /// lineMax_hz (the high band's knocks are broadband, not lines), at least lineProminence
    /// times (10 dB) the median of its neighbourhood, and further than lineModeTolerance
    /// (relative) from every linearised mode of the model (maxModeFrequency_hz covers them);
    /// the strongest linesPerChannel per channel are reported.
    double lineMin_hz = 1;
    double lineMax_hz = 60;
    double lineProminence = 10;
    double lineModeTolerance = 0.10;
    int linesPerChannel = 3;

    /// Significant digits of the numbers in evidence, progress and method texts; BICs,
    /// which differ in their last digits, with more.
    int textDigits = 3;
    int criterionDigits = 6;
};

/// The diagnosis's settings (there is one method; nothing reads them from a file).
inline constexpr DiagnosisSettings kDiagnosisSettings{};

/// A number in the diagnosis's evidence, progress and method texts (textDigits digits).
inline std::string numberText(double x) { return formatSignificant(x, kDiagnosisSettings.textDigits); }

/// A BIC in those texts (criterionDigits digits: BICs differ in their last digits).
inline std::string criterionText(double x) { return formatSignificant(x, kDiagnosisSettings.criterionDigits); }

}  // namespace forkbench

#pragma once
/// What the report compares, computed once from the run folder's inputs: the features of the
/// measured average and of the simulated channels (the definitions of docs/interface.md, the
/// same code on both), the measured-vs-simulated feature table with the study's tolerances, and
/// the verdict in one sentence.
#include "measurement/features.h"
#include "reports/report_inputs.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// The study's acceptance tolerances (docs/reference-figures.md): pk1 and pk2 within 10 %, the
/// pitch frequency within 5 %. calibration.json's `tolerance_pct` overrides them when present.
struct StudyTolerances {
    double pk1_pct = 10.0;
    double pk2_pct = 10.0;
    double pitch_pct = 5.0;
};

/// Features of one signal set; `pitch` is empty with the reason in `pitchError` when the
/// identification finds fewer than two lines.
struct ReportFeatures {
    FeatureWindows windows;
    SignalPeak pk1, pk2;
    std::vector<FreeFallPlateau> freeFall;
    std::optional<PitchIdentification> pitch;
    std::string pitchError;
};

/// One row of the feature table: measured against the simulation before (and after) updating.
struct FeatureComparison {
    std::string name;     ///< pk1, pk2, pitch
    std::string unit;     ///< m/s^2 or Hz
    double measured = 0, initial = 0, calibrated = 0;  ///< calibrated NaN without an updated simulation
    double tolerance_pct = 0;
    double initialError_pct() const;
    double calibratedError_pct() const;
    bool initialPasses() const;
    bool calibratedPasses() const;
};

/// The calibration's check on the runs its fit did not see (calibration.json's "heldout_worse"
/// and "verdict", or the same fields of its "record" section): the calibration page's verdict
/// box and the title page's sentence both quote it.
struct HeldoutJudgement {
    bool worse = false;
    std::string verdict;          ///< calibration.json's one line
    double before = 0, after = 0; ///< held-out relative RMS residual, initial and calibrated model; NaN if absent
};

/// Empty when calibration.json has no held-out check (e.g. a published-objective file).
std::optional<HeldoutJudgement> readHeldoutJudgement(const nlohmann::json& calibration);

struct ReportAnalysis {
    ReportFeatures measured;
    ReportFeatures initial;
    std::optional<ReportFeatures> calibrated;
    std::vector<FeatureComparison> features;  ///< pk1, pk2, pitch
    std::optional<HeldoutJudgement> heldout;
    std::string verdict;
};

/// @throws InputError when the measured or simulated channels lack FL_az or the windows
/// leave the record.
ReportAnalysis analyseReport(const ReportInputs& inputs);

/// `extractFeatures` with the pitch identification's failure kept as a message.
ReportFeatures calcReportFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m);

}  // namespace forkbench

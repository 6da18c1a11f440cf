#pragma once
/// The result files of a calibration run (calibration_run.h): the published acceptance on
/// the whole record, calibration.json (calibration.infeasible.json) and
/// vehicle.calibrated.json.
#include "calibration/calibration_spec.h"
#include "calibration/chosen_point_check.h"
#include "calibration/evaluation_cache.h"
#include "calibration/objective.h"
#include "calibration/optimizer.h"
#include "calibration/parameter_map.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

/// The whole-record errors against the measured targets, in % of the measured value;
/// feasible when pk2 and pitch are within the published tolerances (pk1 is the objective:
/// missing it is a warning, not infeasibility).
struct CalibrationAcceptance {
    double pk1Error_pct = 0, pk2Error_pct = 0, pitchError_pct = 0;
    bool feasible = false;
};

CalibrationAcceptance judgeAcceptance(const TargetValues& calibrated, const MeasuredTargets& measured,
                                      const TargetTolerances& tolerances);

/// 100 (value - measured) / measured, signed.
double errorPct(double value, double measured);

/// One target of calibration.json: measured, initial, calibrated, initial_error_pct,
/// error_pct, tolerance_pct, pass (|error_pct| <= tolerance_pct; a NaN value fails and is
/// written as null).
nlohmann::json targetJson(double measured, double initial, double calibrated, double tolerance_pct);

/// One parameter's row of calibration.json: name, unit, scale, initial, calibrated, bounds,
/// change_pct; each objective adds what its identifiability says.
nlohmann::json parameterJson(const BoundParameter& parameter, double calibrated);

/// What calibration.json reports, gathered by runCalibration.
struct CalibrationResult {
    std::string algorithm;
    ObjectiveKind kind = ObjectiveKind::Published;
    int evaluations = 0;
    int maxEvaluations = 0;
    OptimizerOutcome outcome;
    HistoryRow chosen;
    bool returnedKnown = false;     ///< the optimiser's returned point is among the evaluations
    bool returnedFeasible = false;  ///< ... and feasible
    bool returnedIsChosen = false;
    TargetValues initial, calibrated;  ///< whole record
    CalibrationAcceptance acceptance;
    double finiteDifferenceStep = 0;
    ChosenPointIdentifiability identifiability;
    const IdentifiabilityReport* identifiabilityUsed = nullptr;  ///< of the run's objective
    std::vector<std::string> warnings;
};

/// calibration.json's warnings, in order: the failed identifiability runs, the optimiser's
/// returned point if it was not kept, pk1 outside its tolerance, the parameters the data
/// cannot fix.
std::vector<std::string> calibrationWarnings(const CalibrationResult& result, const TargetTolerances& tolerances);

nlohmann::json calibrationJson(const CalibrationResult& result, const ParameterMap& map,
                               const CalibrationSpec& spec, const MeasuredTargets& measured);

/// What a calibrated vehicle file records of the calibration that made it (its
/// "calibration" section, docs/data-format.md): the command, objective, algorithm and test,
/// and per parameter its value, bounds, scale and whether the data fixed it. The diagnosis
/// refits only the identified ones (diagnosis_base_parameters.h).
struct CalibrationProvenance {
    std::string objective, algorithm, test;
    std::vector<bool> identified;  ///< per map parameter
};

/// Writes the vehicle file, standalone, with the calibrated values, `descriptionSuffix`
/// appended to its description and the "calibration" section, to `path`; checks that it
/// reads back.
void writeCalibratedVehicle(const std::string& vehicleFile, const ParameterMap& map,
                            const std::vector<double>& physical, const std::string& descriptionSuffix,
                            const CalibrationProvenance& provenance, const std::string& path);

}  // namespace forkbench

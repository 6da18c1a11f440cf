#pragma once
/// The result files of a diagnosis (docs/data-format.md): diagnosis.json, vehicle.extended.json,
/// timing.json, and per model (baseline/, candidates/<id>/) calibration.json and
/// vehicle.calibrated.json, controls/<id>/calibration.json, and signature.csv (the level
/// inside the shown candidate's signature band of the measured held-out average, the base
/// and the extended record). history.csv is written by the fit itself.
#include "diagnosis/diagnosis_assessment.h"
#include "diagnosis/diagnosis_control.h"
#include "calibration/parameter_map.h"
#include "measurement/features.h"
#include "common/stopwatch.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

/// Everything the files describe.
struct DiagnosisResult {
    const DiagnosisData& data;
    const SignalFeatures* measured;       ///< null if the features could not be extracted
    const nlohmann::json& vehicleJson;    ///< the vehicle file, inlined (its own accuracy)
    const ParameterMap& baseMap;
    double integratorAccuracy;
    const Assessment& base;
    const std::vector<Assessment>& candidates;
    const Assessment* verdict;            ///< null: none
    std::vector<Symptom> symptoms;
    std::vector<std::string> evidence;
    double nEff, tCritical;
    long stepBudget;
    bool fast;
    const std::vector<Assessment>& controls;
    const std::vector<PoolSensitivity>& poolRanking;
    nlohmann::json baseVehicle;           ///< diagnosis.json "base_vehicle"
    const Assessment* shown;              ///< the verdict, else the lowest criterion (signature.csv)
};

struct DiagnosisTotals {
    int evaluations = 0;  ///< of every model
    double wall_s = 0;    ///< when timing.json was written
};

/// Removes diagnosis.json, vehicle.extended.json, timing.json and signature.csv of an earlier
/// run, so that they are present only after a run that finished; without `resume` also the
/// per-model folders (baseline/, candidates/, controls/), so a candidate or control the earlier
/// run tried and this one does not leaves nothing behind.
void removeDiagnosisResults(const std::string& outFolder, bool resume);

/// Writes every file, diagnosis.json last.
DiagnosisTotals writeDiagnosisResults(const std::string& outFolder, const DiagnosisResult& r, const Stopwatch& clock);

}  // namespace forkbench

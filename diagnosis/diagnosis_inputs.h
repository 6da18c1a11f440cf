#pragma once
/// What a diagnosis reads: the vehicle at the diagnosis's accuracy, its file, the measured
/// data split into fit and held-out halves. One function for `diagnose` on rank 0 and for a
/// worker rank that evaluates its candidates (remote_candidate_evaluation.h).
#include "bench/vehicle_spec.h"
#include "diagnosis/diagnosis_base_parameters.h"
#include "diagnosis/diagnosis_data.h"
#include "diagnosis/diagnosis_run.h"
#include "measurement/features.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

namespace forkbench {

struct DiagnosisInputs {
    VehicleSpec vehicle;
    nlohmann::json vehicleJson;  ///< keeps the file's accuracy
    DiagnosisData data;
    std::optional<SignalFeatures> measured;
    std::optional<VehicleCalibrationRecord> calibration;  ///< the file's "calibration" section
};

/// Reads o.vehicleFile and o.testFolder; `say` hears what is left out (a measured pitch
/// that cannot be identified). data.source names the inputs. @throws InputError naming the file and the field.
DiagnosisInputs readDiagnosisInputs(const DiagnosisRunOptions& o, const std::function<void(const std::string&)>& say);

}  // namespace forkbench

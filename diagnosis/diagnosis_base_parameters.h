#pragma once
/// The base parameters a diagnosis fits (the base model and every candidate).
///
/// A vehicle file written by `forkbench calibrate` carries its "calibration" section
/// (calibration_result.h): then the base parameters are the ones that calibration found
/// identifiable, with its bounds and scales, starting at their calibrated values (the
/// file's). What the data could not fix stays where the calibration left it, and joins the
/// control's pool (diagnosis_control.h).
///
/// Any other vehicle file: data/diagnosis/base-parameters.json (every diagnosis) followed,
/// without --fast, by data/diagnosis/base-parameters-full-only.json; both in the
/// calibration spec's format (calibration_spec.h), of which only "parameters" is read.
/// Compiled in at configure time, so the executable needs no data folder.
#include "calibration/calibration_spec.h"

#include <nlohmann/json.hpp>

#include <optional>

#include <string>
#include <vector>

namespace forkbench {

/// The built-in parameters in file order; spec.file and each field read "diagnosis base
/// parameters" and the parameter's name in messages. @throws InputError if a built-in file
/// is invalid.
CalibrationSpec diagnosisBaseParameters(bool fast);

/// The vehicle file's calibration section, if it has one.
struct VehicleCalibrationRecord {
    std::string objective, algorithm, test;
    CalibrationSpec identified;     ///< absolute bounds, the calibration's scales
    CalibrationSpec notIdentified;  ///< same form: what the data did not fix
};

/// @param vehicleJson  the vehicle file, subsystem sections inlined
/// @param file         its path, for messages
/// @return nothing for a file without a "calibration" section.
/// @throws InputError naming the file and field of a malformed section.
std::optional<VehicleCalibrationRecord> readVehicleCalibrationRecord(const nlohmann::json& vehicleJson,
                                                                     const std::string& file);

}  // namespace forkbench

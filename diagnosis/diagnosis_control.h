#pragma once
/// The control of a diagnosis: the base model given as many extra free parameters as a
/// candidate adds, from a fixed pool of base terms, fitted and held out exactly like the
/// candidates. A cause must beat its control on the held-out data: an extension that does
/// no better than the same freedom spent on the truck's own terms explains nothing.
///
/// The pool: the terms the calibration left to the data but the data did not fix (the
/// vehicle file's "calibration" section, its parameters not identified), or, for a vehicle
/// file without one, the default record calibration's terms and the vehicle's own
/// calibration_unknowns (data/calibration/record.json: contacts, hub bushings, mass
/// properties) that the diagnosis does not fit already. One rule picks the k terms: the
/// largest change of the held-out mean square residual when each term alone moves a quarter
/// of its optimiser unit from the base fit (away from a bound it sits on).
#include "bench/vehicle_spec.h"
#include "calibration/calibration_spec.h"
#include "calibration/parameter_map.h"
#include "diagnosis/diagnosis_base_parameters.h"
#include "diagnosis/diagnosis_data.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// The pool's parameters (absolute bounds), those `baseMap` fits already left out.
/// @throws InputError as the calibration spec readers.
CalibrationSpec controlPool(const ParameterMap& baseMap,
                            const std::optional<VehicleCalibrationRecord>& record, const std::string& vehicleFile,
                            const VehicleSpec& vehicle);

struct PoolSensitivity {
    std::string name;
    double step = 0;               ///< optimiser coordinate of the probe (+-0.25)
    double heldoutMsChange = 0;    ///< (m/s^2)^2
    bool ok = false;
    std::string failure;
};

/// Each pool term alone probed from the base fit (`warm`, physical values of baseMap's
/// parameters), on `jobs` threads; ranked by |heldoutMsChange|, failed probes last.
/// `baseHeldoutMs`: the base fit's held-out mean square on the evaluated record.
std::vector<PoolSensitivity> rankPool(const VehicleSpec& vehicle, const CalibrationSpec& base,
                                      const std::vector<double>& warm, const CalibrationSpec& pool,
                                      const DiagnosisData& data, double baseHeldoutMs, long stepBudget, int jobs);

/// The base spec followed by the first k ranked pool terms (fewer if the pool is short).
CalibrationSpec controlSpec(const CalibrationSpec& base, const CalibrationSpec& pool,
                            const std::vector<PoolSensitivity>& ranked, int k);

}  // namespace forkbench

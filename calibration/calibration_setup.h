#pragma once
/// What a calibration reads and builds before its optimiser runs: the vehicle, the measured
/// dataset, the spec with the vehicle's own unknowns, the measured targets and the problem
/// the evaluations solve. One function for `calibrate` on rank 0 and for a worker rank that
/// evaluates its points (remote_evaluation.h): both build the same problem from the same
/// files, so an evaluation gives the same residuals wherever it runs.
#include "bench/vehicle_spec.h"
#include "calibration/calibration_run.h"
#include "calibration/calibration_spec.h"
#include "calibration/objective.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_split.h"

#include <memory>
#include <optional>
#include <string>

namespace forkbench {

struct CalibrationSetup {
    ObjectiveKind kind = ObjectiveKind::Record;
    VehicleSpec vehicle;
    MeasuredDataset dataset;
    CalibrationSpec spec;
    std::string specText;  ///< the spec file's text (the resume fingerprint), or the bundled default's
    MeasuredTargets measured;
    std::optional<RunSplit> split;                 ///< record objective: odd runs fit, even held out
    std::shared_ptr<const RecordTargets> targets;  ///< record objective
    std::unique_ptr<CalibrationProblem> problem;
};

/// Reads o.vehicleFile, o.testFolder and o.specFile (empty: the objective's bundled spec).
/// @throws InputError naming the file and the field.
CalibrationSetup readCalibrationSetup(const CalibrationRunOptions& o);

}  // namespace forkbench

#pragma once
/// A calibration's evaluations on the worker ranks of an MPI job (common/remote_work.h).
/// The context names the command's inputs (vehicle file, test folder, spec file,
/// objective); a worker builds the same problem from them (calibration_setup.h) once, then
/// evaluates every point it is sent. An Evaluation travels as bytes, doubles bit for bit,
/// so the optimiser sees what a local evaluation would have given it.
#include "calibration/calibration_run.h"
#include "calibration/objective.h"

#include <string>

namespace forkbench {

inline constexpr const char* kCalibrationEvaluationTask = "calibration.evaluation";

/// The context of `calibrate`'s evaluations.
std::string calibrationTaskContext(const CalibrationRunOptions& o);

/// A worker's task: the payload is the point's physical values.
std::string runCalibrationEvaluationTask(const std::string& context, const std::string& payload);

std::string encodeEvaluation(const Evaluation& e);
/// @throws ComputationError for a message that is not one.
Evaluation decodeEvaluation(const std::string& bytes);

}  // namespace forkbench

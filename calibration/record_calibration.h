#pragma once
/// `forkbench calibrate` with the record objective (the default): least squares of the
/// record residuals (record_objective.h) by Levenberg-Marquardt (least_squares.h), fitted on
/// the odd runs, judged on the even runs, with confidence intervals (confidence_intervals.h).
/// Writes into the output folder:
///   calibration.json         algorithm "lm", objective "record", the solver's account,
///                            parameters (initial, calibrated, bounds, 95 % interval,
///                            identified), targets on the fit half (measured, initial,
///                            calibrated, error %, tolerance, pass) with the line pattern,
///                            record (both halves before/after, heldout_worse, verdict),
///                            warnings
///   history.csv, vehicle.calibrated.json, timing.json, resume.json (as every objective)
/// A target outside its tolerance after the fit is reported as failed on it (calibration.json
/// and the summary), not hidden; the files are written and the exit code is 0, since the
/// model is still the best least-squares fit. A result worse on held-out data says so in
/// the summary's verdict and calibration.json.
#include "calibration/calibration_run.h"

namespace forkbench {

/// @throws InputError (exit 2) for bad inputs (also a dataset with fewer than two runs),
/// ComputationError (exit 1) when the starting model or the solver fails.
CalibrationRunSummary runRecordCalibration(const CalibrationRunOptions& options);

}  // namespace forkbench

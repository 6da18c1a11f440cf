#pragma once
/// `forkbench calibrate` as a library call: reads the inputs, runs the optimiser, re-checks
/// the published constraints on the chosen point with the whole record, and writes the
/// contract's files into the output folder:
///   calibration.json         algorithm, objective, evaluations, feasible, parameters
///                            (initial, calibrated, bounds, identifiable), targets
///                            (measured / initial / calibrated / error % / tolerance / pass),
///                            the problem's size, identifiability of both objectives, warnings
///   history.csv              one row per finished evaluation (evaluation_cache.h)
///   vehicle.calibrated.json  the vehicle file, standalone, with the calibrated values
///   timing.json              {"wall_time_s", "steps", "evaluations"}
///   resume.json              the fingerprint of the inputs that --resume checks
/// An infeasible result (the published pk2 or pitch tolerance missed on the whole record)
/// writes calibration.infeasible.json instead of calibration.json and no calibrated
/// vehicle, and throws ComputationError (exit code 1).
#include "calibration/calibration_spec.h"

#include <cmath>
#include <functional>
#include <vector>
#include <optional>
#include <string>

namespace forkbench {

struct CalibrationRunOptions {
    std::string vehicleFile;
    std::string testFolder;
    std::string outFolder = "forkbench-out/calibrate";
    /// empty: the bundled data/calibration/record.json (record objective) or
    /// data/calibration/published.json (published and signal objectives)
    std::string specFile;
    /// empty: "lm" for the record objective, "cobyla" for the others
    std::string algorithm;
    std::string objective = "record";
    int jobs = 1;
    std::optional<int> maxEvaluations;  ///< overrides the spec's optimiser.max_evaluations
    bool resume = false;
    std::function<void(const std::string&)> progress;  ///< stderr lines in the command
};

struct CalibrationRunSummary {
    bool feasible = false;
    int evaluations = 0;              ///< distinct points of this calibration (history rows used)
    int simulated = 0;                ///< of which simulated by this process
    int reused = 0;                   ///< of which answered from history.csv (--resume)
    double pk1Error_pct = 0, pk2Error_pct = 0, pitchError_pct = 0;
    double bounceError_pct = std::nan("");  ///< record objective only
    double wallTime_s = 0;
    std::string status;
    std::string algorithm;                 ///< the one that ran
    bool heldoutWorse = false;             ///< the calibrated record is worse on the even runs
    std::string verdict;                   ///< heldout_record.h's one line (empty without runs)
    std::vector<std::string> failedTargets;  ///< record objective: targets outside tolerance
};

/// The algorithm a run uses: `algorithm`, or the objective's default when empty.
/// @throws InputError for lm with another objective than record, or record with another
/// algorithm than lm.
std::string resolveCalibrationAlgorithm(const std::string& algorithm, const std::string& objective);

/// @throws InputError (exit 2) for bad inputs, ComputationError (exit 1) for a failed or
/// infeasible calibration.
CalibrationRunSummary runCalibration(const CalibrationRunOptions& options);

}  // namespace forkbench

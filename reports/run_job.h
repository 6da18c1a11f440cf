#pragma once
/// `forkbench run`, the main job: simulate, loads (on simulate/loads.csv), calibrate, the
/// calibrated vehicle's simulation, diagnose, then run.json and report.pdf, all in one run
/// folder (docs/interface.md). Each step is one entry of `listRunSteps`, one library call; a
/// step without an entry point (empty `execute`) is recorded in run.json as `not_available`
/// with the reason, never faked.
///
/// Before the first step the run folder's previous results (run.json, report.pdf,
/// report_data/ and the step folders) are removed, so nothing in it can be mistaken for a
/// result of this run; other files in the folder are left alone.
#include "reports/test_report.h"

#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct RunJobArguments {
    std::string vehicle = "data/vehicles/traigo80/vehicle.json";
    std::string test = "data/tests/traigo80-bump-11kmh";
    std::string out = "forkbench-out/run";
    std::string forkbenchVersion = "unknown";
    std::string gitRevision = "unknown";
    /// Progress lines (stderr in the command).
    std::function<void(const std::string&)> progress;
};

/// What a step sees: the resolved inputs and the run folder.
struct RunJobContext {
    RunJobArguments arguments;
    std::string outFolder;
    std::function<void(const std::string&)> progress;
};

/// A step's result: whether it ran (a step may find nothing to do) and its one-line summary.
struct RunStepOutcome {
    bool ran = true;
    std::string summary;
};

struct RunStepDefinition {
    std::string name;
    std::string folder;   ///< relative to the run folder
    /// Runs the step. Empty: no entry point in this build.
    std::function<RunStepOutcome(const RunJobContext&)> execute;
    /// Why the step cannot run when `execute` is empty.
    std::string unavailableReason;
};

/// simulate, loads, calibrate, simulate-calibrated (the calibrated vehicle, when calibrate
/// wrote one), diagnose, in this order.
std::vector<RunStepDefinition> listRunSteps();

struct RunJobResult {
    std::string summary;  ///< the one line for stdout
    ReportResult report;
    /// Steps whose computation failed ("name: reason"); the command then exits 1.
    std::vector<std::string> failures;
};

/// A step whose computation fails (ComputationError) is recorded as `failed` in run.json and
/// on the report, the others still run, and the failure is returned in `failures`.
/// @throws InputError (exit 2) for missing or malformed inputs, naming the file and, for the
/// defaults, the working directory they were looked up in; the run folder then holds no
/// run.json or report.
RunJobResult runMainJob(const RunJobArguments& arguments);

}  // namespace forkbench

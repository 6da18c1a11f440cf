#include "reports/run_job.h"

#include "calibration/calibration_run.h"
#include "diagnosis/diagnosis_run.h"
#include "measurement/measured_dataset.h"
#include "measurement/simulation.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/output_folder.h"
#include "common/number_format.h"
#include "common/stopwatch.h"
#include "common/test_definition.h"
#include "loads/loads_command.h"
#include "reports/run_manifest.h"
#include "reports/simulation_outputs.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

namespace forkbench {

namespace fs = std::filesystem;

namespace {

std::string simulateInto(const RunJobContext& c, const std::string& vehicleFile, const std::string& folder) {
    const VehicleSpec vehicle = readVehicleSpec(vehicleFile);
    const TestDefinition test = readTestDefinition(c.arguments.test);
    SimulationOptions options;
    options.bump.progress = [&](const std::string& m) { c.progress(folder + ": " + m); };
    const SimulationOutcome o = simulateBumpTest(vehicle, test, options);
    writeSimulationOutputs((fs::path(c.outFolder) / folder).string(), vehicle, test, o);
    return vehicle.name + ": pk1 " + formatFixed(o.pk1.value_mps2, 2) + " m/s^2 at " + formatFixed(o.pk1.time_s, 3) +
           " s, pk2 " + formatFixed(o.pk2.value_mps2, 2) + " m/s^2 at " + formatFixed(o.pk2.time_s, 3) + " s, pitch " +
           formatFixed(o.pitchModal_hz, 3) + " Hz; " + formatFixed(o.run.simulatedTime_s, 2) + " s simulated";
}

RunStepOutcome runSimulateStep(const RunJobContext& c) { return {true, simulateInto(c, c.arguments.vehicle, "simulate")}; }

RunStepOutcome runLoadsStep(const RunJobContext& c) {
    LoadsCommandArguments a;
    a.input = (fs::path(c.outFolder) / "simulate" / "loads.csv").string();
    a.out = (fs::path(c.outFolder) / "loads").string();
    return {true, runLoadsCommand(a)};
}

/// Model updating with the calibrate command's defaults (the record objective, bundled
/// data/calibration/record.json, Levenberg-Marquardt) on every core.
RunStepOutcome runCalibrateStep(const RunJobContext& c) {
    CalibrationRunOptions o;
    o.vehicleFile = c.arguments.vehicle;
    o.testFolder = c.arguments.test;
    o.outFolder = (fs::path(c.outFolder) / "calibrate").string();
    o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    o.progress = [&](const std::string& m) { c.progress("calibrate: " + m); };
    const CalibrationRunSummary s = runCalibration(o);
    std::string failed;
    for (const std::string& t : s.failedTargets) failed += " " + t;
    return {true, s.algorithm + ", " + std::to_string(s.evaluations) + " evaluations: pk1 " +
                      formatFixed(s.pk1Error_pct, 2) + " %, pk2 " + formatFixed(s.pk2Error_pct, 2) + " %, pitch " +
                      formatFixed(s.pitchError_pct, 2) + " %" +
                      (std::isfinite(s.bounceError_pct) ? ", bounce " + formatFixed(s.bounceError_pct, 2) + " %" : "") +
                      (failed.empty() ? "" : "; FAILED on" + failed) + "; " + s.verdict + " in " +
                      formatFixed(s.wallTime_s, 1) + " s"};
}

/// The diagnosis (the diagnose command's defaults: the full, not the fast, mode) on every
/// core, starting from the calibrated vehicle when the calibration wrote one: what the
/// diagnosis finds missing must be missing from the best model, not from the uncalibrated one.
RunStepOutcome runDiagnoseStep(const RunJobContext& c) {
    DiagnosisRunOptions o;
    const fs::path calibrated = fs::path(c.outFolder) / "calibrate" / "vehicle.calibrated.json";
    std::error_code ec;
    o.vehicleFile = fs::is_regular_file(calibrated, ec) ? calibrated.string() : c.arguments.vehicle;
    o.testFolder = c.arguments.test;
    o.outFolder = (fs::path(c.outFolder) / "diagnose").string();
    o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    o.progress = [&](const std::string& m) { c.progress("diagnose: " + m); };
    const DiagnosisRunSummary s = runDiagnosis(o);
    return {true, "cause " + s.cause + ", held-out residual " + formatFixed(s.baselineHeldoutRms_mps2, 3) + " -> " +
                      formatFixed(s.extendedHeldoutRms_mps2, 3) + " m/s^2 (gain " + formatFixed(s.gain_pct, 1) + " %), " +
                      std::to_string(s.candidates) + " candidates, " + std::to_string(s.evaluations) +
                      " evaluations in " + formatFixed(s.wallTime_s, 1) + " s"};
}

/// The calibrated vehicle through the same bump test, for the report's "after updating".
RunStepOutcome runCalibratedSimulationStep(const RunJobContext& c) {
    const fs::path calibrated = fs::path(c.outFolder) / "calibrate" / "vehicle.calibrated.json";
    std::error_code ec;
    if (!fs::is_regular_file(calibrated, ec)) return {false, "no calibrate/vehicle.calibrated.json (calibration did not run)"};
    return {true, simulateInto(c, calibrated.string(), "simulate-calibrated")};
}

/// A path as given, checked; the message names the working directory for relative paths.
void requireExisting(const std::string& path, bool folder, const std::string& option, const std::string& defaultValue) {
    std::error_code ec;
    const bool ok = folder ? fs::is_directory(path, ec) : fs::is_regular_file(path, ec);
    if (ok) return;
    std::ostringstream msg;
    msg << option << ": " << (folder ? "folder" : "file") << " \"" << path << "\" not found";
    if (fs::path(path).is_relative()) msg << " (relative to the working directory " << fs::current_path().string() << ")";
    if (path == defaultValue)
        msg << "; this is the bundled default: run from the repository root, install forkbench (its bundled data "
               "is then found in <prefix>/share/forkbench) or pass " << option;
    throw InputError(msg.str());
}


}  // namespace

std::vector<RunStepDefinition> listRunSteps() {
    return {
        {"simulate", "simulate", runSimulateStep, ""},
        {"loads", "loads", runLoadsStep, ""},
        {"calibrate", "calibrate", runCalibrateStep, ""},
        {"simulate-calibrated", "simulate-calibrated", runCalibratedSimulationStep, ""},
        {"diagnose", "diagnose", runDiagnoseStep, ""},
    };
}

RunJobResult runMainJob(const RunJobArguments& arguments) {
    const RunJobArguments defaults;
    requireExisting(arguments.vehicle, false, "--vehicle", defaults.vehicle);
    requireExisting(arguments.test, true, "--test", defaults.test);
    auto progress = [&](const std::string& m) {
        if (arguments.progress) arguments.progress(m);
    };

    // Read and hash every input first: a bad file stops the run before anything is written.
    const VehicleSpec vehicle = readVehicleSpec(arguments.vehicle);
    const MeasuredDataset dataset = readMeasuredDataset(arguments.test);
    RunManifest manifest;
    manifest.forkbenchVersion = arguments.forkbenchVersion;
    manifest.gitRevision = arguments.gitRevision;
    manifest.createdUtc = formatUtcNow();
    manifest.vehicleFile = fs::absolute(arguments.vehicle).lexically_normal().string();
    manifest.vehicleName = vehicle.name;
    manifest.testFolder = fs::absolute(arguments.test).lexically_normal().string();
    manifest.testName = dataset.test.name;
    manifest.inputs = collectRunInputs(arguments.vehicle, arguments.test, dataset.runFiles);
    progress("inputs: " + std::to_string(manifest.inputs.size()) + " files hashed (SHA-256)");

    const OutputFolderLock lock(arguments.out, "run");
    removeEarlierResults(arguments.out, {"run.json", "report.pdf", "report_data", "simulate", "loads", "calibrate",
                                         "simulate-calibrated", "diagnose"});
    const RunJobContext context{arguments, arguments.out, progress};
    const std::vector<RunStepDefinition> steps = listRunSteps();
    RunJobResult result;
    std::string done, unavailable, failed;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const RunStepDefinition& step = steps[k];
        RunStep record{step.name, step.folder, "not_available", step.unavailableReason, 0.0};
        const std::string counter = "[" + std::to_string(k + 1) + "/" + std::to_string(steps.size()) + "] ";
        bool ran = false;
        if (step.execute) {
            progress(counter + step.name);
            const Stopwatch stopwatch;
            try {
                const RunStepOutcome outcome = step.execute(context);
                record.summary = outcome.summary;
                ran = outcome.ran;
                record.status = ran ? "done" : "not_available";
            } catch (const ComputationError& e) {
                // A failed computation (a diverged run, an infeasible calibration) is recorded
                // and reported; the steps that do not need its result still run, and the job
                // exits 1 at the end.
                record.status = "failed";
                record.summary = e.what();
                result.failures.push_back(step.name + ": " + e.what());
            }
            record.wallTime_s = stopwatch.elapsed_s();
        }
        std::string& list = record.status == "done" ? done : record.status == "failed" ? failed : unavailable;
        list += (list.empty() ? "" : ", ") + step.name;
        progress(counter + step.name + ": " + (record.status == "done" ? "" : record.status == "failed" ? "FAILED: " : "not run: ") +
                 record.summary);
        manifest.steps.push_back(record);
    }
    writeJsonFile((fs::path(arguments.out) / "run.json").string(), makeRunManifestJson(manifest));

    progress("report: writing " + (fs::path(arguments.out) / manifest.report).string());
    ReportOptions options;
    options.generator = "forkbench " + arguments.forkbenchVersion + " (" + arguments.gitRevision + ")";
    result.report = writeTestReport(arguments.out, (fs::path(arguments.out) / manifest.report).string(), options);
    std::ostringstream s;
    s << "run: " << vehicle.name << " on " << dataset.test.name << ": " << done << " done";
    if (!failed.empty()) s << "; FAILED: " << failed;
    if (!unavailable.empty()) s << "; not run: " << unavailable;
    s << "; report " << result.report.pages << " pages -> " << result.report.pdf;
    result.summary = s.str();
    return result;
}

}  // namespace forkbench

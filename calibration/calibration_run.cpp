#include "calibration/calibration_run.h"

#include "bench/vehicle_file.h"
#include "calibration/calibration_evaluator.h"
#include "calibration/calibration_result.h"
#include "calibration/chosen_point_check.h"
#include "calibration/evaluation_cache.h"
#include "calibration/objective.h"
#include "calibration/optimizer.h"
#include "calibration/parameter_map.h"
#include "calibration/run_limits.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/stopwatch.h"
#include "measurement/measured_dataset.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

namespace forkbench {

namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string hex(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

void removeIfExists(const fs::path& p) {
    std::error_code ec;
    fs::remove(p, ec);
}

/// Prepares the output folder: with --resume, checks that resume.json's fingerprint is
/// this run's inputs' (--resume continues only the same problem); removes the result files
/// of an earlier run and writes resume.json.
void prepareOutputFolder(const CalibrationRunOptions& o, const CalibrationSpec& spec, const std::string& specText) {
    const fs::path out(o.outFolder);
    makeDirectories(out.string());
    const std::string inputs = readVehicleJsonInlined(o.vehicleFile).dump() + "\n" + specText + "\n" +
                               readText((fs::path(o.testFolder) / "test.json").string()) + "\n" +
                               readText((fs::path(o.testFolder) / "average.csv").string()) + "\n" + o.algorithm +
                               "\n" + o.objective;
    const std::string print = hex(fingerprint(inputs));
    const fs::path resumeFile = out / "resume.json";
    if (o.resume && fs::exists(resumeFile)) {
        const nlohmann::json r = readJsonFile(resumeFile.string());
        const std::string previous = r.value("fingerprint", std::string());
        if (previous != print)
            throw InputError(resumeFile.string() + ": fingerprint: \"" + previous +
                             "\" was written for other inputs (vehicle, spec, dataset, algorithm or objective) than "
                             "this run's \"" + print + "\": run without --resume or use another --out");
    }
    for (const char* stale : {"calibration.json", "calibration.infeasible.json", "vehicle.calibrated.json", "timing.json"})
        removeIfExists(out / stale);
    writeJsonFile(resumeFile.string(), {{"fingerprint", print},
                                        {"algorithm", o.algorithm},
                                        {"objective", o.objective},
                                        {"vehicle", o.vehicleFile},
                                        {"test", o.testFolder},
                                        {"spec", o.specFile.empty() ? std::string(spec.file) : o.specFile}});
}

OptimizerSettings optimizerSettings(const CalibrationSpec& spec, ObjectiveKind kind,
                                    const std::optional<int>& maxEvaluations) {
    OptimizerSettings st;
    st.maxEvaluations = maxEvaluations ? *maxEvaluations : spec.optimiser.maxEvaluations;
    st.initialStep = spec.optimiser.initialStep;
    st.xTolerance = spec.optimiser.xTolerance;
    st.finiteDifferenceStep = spec.optimiser.finiteDifferenceStep;
    st.population = spec.optimiser.population;
    st.multistartSamples = spec.optimiser.multistartSamples;
    st.multistartStarts = spec.optimiser.multistartStarts;
    st.seed = spec.optimiser.seed;
    if (kind == ObjectiveKind::Published && spec.optimiser.stopPk1Error_pct > 0)
        st.stopValue = std::pow(spec.optimiser.stopPk1Error_pct / 100.0, 2);
    return st;
}

/// Where the optimiser's returned point stands among the evaluations (forkbench reports
/// its own best evaluation, result.chosen, whatever the optimiser returned).
void checkReturnedPoint(CalibrationResult& result, const CalibrationEvaluator& evaluator, const ParameterMap& map) {
    const std::vector<double> returnedPhysical = map.toPhysical(result.outcome.returned);
    bool feasible = false;
    for (const HistoryRow& r : evaluator.points())
        if (r.physical == returnedPhysical) {
            result.returnedKnown = true;
            feasible = r.evaluation.feasible();
        }
    result.returnedFeasible = result.returnedKnown && feasible;
    result.returnedIsChosen = returnedPhysical == result.chosen.physical;
}

CalibrationRunSummary summarise(const CalibrationResult& result, const CalibrationEvaluator& evaluator) {
    CalibrationRunSummary summary;
    summary.feasible = result.acceptance.feasible;
    summary.evaluations = result.evaluations;
    summary.simulated = evaluator.simulated();
    summary.reused = evaluator.reused();
    summary.pk1Error_pct = result.acceptance.pk1Error_pct;
    summary.pk2Error_pct = result.acceptance.pk2Error_pct;
    summary.pitchError_pct = result.acceptance.pitchError_pct;
    summary.status = result.outcome.status;
    return summary;
}

}  // namespace

CalibrationRunSummary runCalibration(const CalibrationRunOptions& o) {
    const Stopwatch clock;
    auto say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    const std::unique_ptr<Optimizer> optimizer = makeOptimizer(o.algorithm);
    const ObjectiveKind kind = parseObjectiveKind(o.objective);
    const VehicleSpec vehicle = readVehicleSpec(o.vehicleFile);
    const MeasuredDataset dataset = readMeasuredDataset(o.testFolder);
    const CalibrationSpec spec = o.specFile.empty() ? readDefaultCalibrationSpec() : readCalibrationSpec(o.specFile);
    const std::string specText = o.specFile.empty() ? defaultCalibrationSpecText() : readText(o.specFile);
    const ParameterMap map(spec, vehicle);
    const MeasuredTargets measured = calcMeasuredTargets(dataset, vehicle.wheelbase_m());
    const CalibrationProblem problem(vehicle, dataset.test, measured, map, spec, kind);
    const std::size_t n = map.size();

    const fs::path out(o.outFolder);
    prepareOutputFolder(o, spec, specText);
    EvaluationHistory history((out / "history.csv").string(), map.names(), o.resume, problem.constraintCount());
    if (o.resume) say(std::to_string(history.resumedRows()) + " finished evaluations in history.csv");

    // The whole-record run at the initial values, beside the optimiser when a core is free.
    const std::vector<double> initial = map.initialPhysical();
    std::future<PointSimulation> initialRun =
        std::async(o.jobs >= 2 ? std::launch::async : std::launch::deferred,
                   [&] { return simulatePoint(problem, initial, true); });

    CalibrationEvaluator evaluator(problem, history, o.jobs, [&](const std::string& m) { say(m); });
    OptimizerProblem op;
    op.lower = map.lowerZ();
    op.upper = map.upperZ();
    op.start = map.toOptimiser(initial);
    op.constraintCount = problem.constraintCount();
    op.evaluate = evaluator.batchEvaluator();
    op.jobs = o.jobs;
    const OptimizerSettings st = optimizerSettings(spec, kind, o.maxEvaluations);
    say(optimizer->name() + " on the " + objectiveName(kind) + " objective: " + std::to_string(n) +
        " parameters, at most " + std::to_string(st.maxEvaluations) + " evaluations, " + std::to_string(o.jobs) +
        " jobs");
    CalibrationResult result;
    result.algorithm = o.algorithm;
    result.kind = kind;
    result.maxEvaluations = st.maxEvaluations;
    result.outcome = optimizer->minimize(op, st);
    history.rewriteSorted();

    // Keep the best evaluation ourselves; re-check the returned point.
    result.chosen = evaluator.best();
    const HistoryRow& chosen = result.chosen;
    checkReturnedPoint(result, evaluator, map);
    say("optimiser: " + result.outcome.status + "; best evaluation: stream " + std::to_string(chosen.stream) +
        " step " + std::to_string(chosen.step) + (chosen.evaluation.feasible() ? " (feasible)" : " (infeasible)"));

    // The whole record at the chosen point, and the identifiability differences, in parallel.
    say("re-checking the chosen point on the whole record and " + std::to_string(n + 1) +
        " finite-difference runs for identifiability");
    result.finiteDifferenceStep = spec.optimiser.finiteDifferenceStep;
    const ChosenPointRuns runs =
        simulateAroundChosenPoint(problem, chosen.physical, result.finiteDifferenceStep, o.jobs);
    const PointSimulation initialSim = initialRun.get();
    if (!initialSim.ok) throw ComputationError("the initial model failed: " + initialSim.failure);
    if (!runs.whole.ok) throw ComputationError("the chosen point failed on the whole record: " + runs.whole.failure);
    result.identifiability = analyseChosenPoint(runs, map, spec);
    result.identifiabilityUsed = kind == ObjectiveKind::Signal && result.identifiability.signalReport
                                     ? &*result.identifiability.signalReport
                                     : &result.identifiability.publishedReport;

    // The published acceptance on the whole record.
    const TargetTolerances& tol = spec.tolerances;
    result.initial = initialSim.targets;
    result.calibrated = runs.whole.targets;
    result.acceptance = judgeAcceptance(result.calibrated, measured, tol);
    const CalibrationAcceptance& acc = result.acceptance;
    result.warnings = calibrationWarnings(result, tol);
    result.evaluations = static_cast<int>(evaluator.points().size());
    const nlohmann::json resultJson = calibrationJson(result, map, spec, measured);

    CalibrationRunSummary summary = summarise(result, evaluator);
    const long allSteps = evaluator.integratorSteps() + initialSim.steps + runs.integratorSteps();
    summary.wallTime_s = clock.elapsed_s();
    writeJsonFile((out / "timing.json").string(),
                  {{"wall_time_s", summary.wallTime_s}, {"steps", allSteps}, {"evaluations", summary.evaluations},
                   {"simulated", summary.simulated}, {"reused_from_history", summary.reused}, {"jobs", o.jobs}});
    if (!acc.feasible) {
        writeJsonFile((out / "calibration.infeasible.json").string(), resultJson);
        std::ostringstream msg;
        msg << "calibration infeasible on the whole record: pk2 error " << acc.pk2Error_pct << " % (tolerance "
            << tol.pk2_pct << " %), pitch error " << acc.pitchError_pct << " % (tolerance " << tol.pitch_pct
            << " %); details in " << (out / "calibration.infeasible.json").string();
        throw ComputationError(msg.str());
    }
    writeCalibratedVehicle(o.vehicleFile, map, chosen.physical,
                           " Calibrated by forkbench calibrate (" + o.algorithm + ", " + objectiveName(kind) +
                               " objective) on " + dataset.test.name + ".",
                           (out / "vehicle.calibrated.json").string());
    writeJsonFile((out / "calibration.json").string(), resultJson);
    return summary;
}

}  // namespace forkbench

#include "calibration/calibration_run.h"

#include "bench/vehicle_file.h"
#include "calibration/calibration_evaluator.h"
#include "calibration/calibration_output.h"
#include "calibration/record_calibration.h"
#include "calibration/calibration_result.h"
#include "calibration/calibration_setup.h"
#include "calibration/remote_evaluation.h"
#include "calibration/chosen_point_check.h"
#include "calibration/evaluation_cache.h"
#include "calibration/heldout_record.h"
#include "measurement/run_split.h"
#include "calibration/objective.h"
#include "calibration/optimizer.h"
#include "calibration/parameter_map.h"
#include "calibration/run_limits.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/remote_work.h"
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

std::string resolveCalibrationAlgorithm(const std::string& algorithm, const std::string& objective) {
    const ObjectiveKind kind = parseObjectiveKind(objective);
    if (algorithm.empty()) return kind == ObjectiveKind::Record ? "lm" : "cobyla";
    if (kind == ObjectiveKind::Record && algorithm != "lm")
        throw InputError("--algorithm: \"" + algorithm +
                         "\" does not solve the record objective (a least-squares problem): use lm");
    if (kind != ObjectiveKind::Record && algorithm == "lm")
        throw InputError("--algorithm: lm solves the record objective only (the " + objective +
                         " objective has constraints): use cobyla, auglag, isres, mlsl or ipopt");
    return algorithm;
}

CalibrationRunSummary runCalibration(const CalibrationRunOptions& options) {
    CalibrationRunOptions o = options;
    o.algorithm = resolveCalibrationAlgorithm(o.algorithm, o.objective);
    if (parseObjectiveKind(o.objective) == ObjectiveKind::Record) {
        CalibrationRunSummary s = runRecordCalibration(o);
        s.algorithm = o.algorithm;
        return s;
    }
    const Stopwatch clock;
    auto say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    const std::unique_ptr<Optimizer> optimizer = makeOptimizer(o.algorithm);
    const CalibrationSetup setup = readCalibrationSetup(o);
    const ObjectiveKind kind = setup.kind;
    const VehicleSpec& vehicle = setup.vehicle;
    const MeasuredDataset& dataset = setup.dataset;
    const CalibrationSpec& spec = setup.spec;
    const MeasuredTargets& measured = setup.measured;
    const CalibrationProblem& problem = *setup.problem;
    const ParameterMap& map = problem.map();
    const std::size_t n = map.size();

    const fs::path out(o.outFolder);
    const OutputFolderLock lock = prepareCalibrationOutput(o, spec, setup.specText);
    EvaluationHistory history((out / "history.csv").string(), map.names(), o.resume, problem.constraintCount());
    if (o.resume) say(std::to_string(history.resumedRows()) + " finished evaluations in history.csv");

    // The whole-record run at the initial values, beside the optimiser when a core is free.
    const std::vector<double> initial = map.initialPhysical();
    std::future<PointSimulation> initialRun =
        std::async(o.jobs >= 2 ? std::launch::async : std::launch::deferred,
                   [&] { return simulatePoint(problem, initial, true); });

    CalibrationEvaluator evaluator(problem, history, o.jobs, [&](const std::string& m) { say(m); },
                                   calibrationTaskContext(o));
    OptimizerProblem op;
    op.lower = map.lowerZ();
    op.upper = map.upperZ();
    op.start = map.toOptimiser(initial);
    op.constraintCount = problem.constraintCount();
    op.evaluate = evaluator.batchEvaluator();
    op.jobs = simulationThreads(o.jobs);  // MLSL's local searches side by side, on every worker thread under MPI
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
    nlohmann::json resultJson = calibrationJson(result, map, problem.spec(), measured);
    // Never better on paper and worse in fact: the held-out record before and after, with the
    // record objective's conditioning, whenever the dataset has runs to hold out.
    std::optional<HeldoutRecordCheck> heldout;
    try {
        const RunSplit split = splitRunsOddEven(dataset, measured.windows, "the held-out check");
        const RecordTargets targets = makeRecordTargets(dataset, split, vehicle.wheelbase_m(), spec.record);
        heldout = checkHeldoutRecord(targets, spec.record, initialSim.channels, initialSim.features, runs.whole.channels,
                                     runs.whole.features);
        resultJson["record"] = heldoutRecordJson(*heldout, targets, spec.record);
        resultJson["heldout_worse"] = heldout->worse;
        resultJson["verdict"] = heldout->verdict;
        if (heldout->worse)
            resultJson["warnings"].insert(resultJson["warnings"].begin(), "the calibrated model is " + heldout->verdict);
    } catch (const InputError& e) {  // no runs to hold out, or no body lines in them
        resultJson["record"] = nullptr;
        resultJson["heldout_worse"] = nullptr;
        resultJson["verdict"] = std::string("no held-out check: ") + e.what();
    }

    CalibrationRunSummary summary = summarise(result, evaluator);
    summary.algorithm = o.algorithm;
    summary.verdict = resultJson["verdict"].get<std::string>();
    summary.heldoutWorse = heldout && heldout->worse;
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
    const CalibrationProvenance provenance{objectiveName(kind), o.algorithm, dataset.test.name,
                                          result.identifiabilityUsed->identifiable};
    writeCalibratedVehicle(o.vehicleFile, map, chosen.physical,
                           " Calibrated by forkbench calibrate (" + o.algorithm + ", " + objectiveName(kind) +
                               " objective) on " + dataset.test.name + ".",
                           provenance, (out / "vehicle.calibrated.json").string());
    writeJsonFile((out / "calibration.json").string(), resultJson);
    return summary;
}

}  // namespace forkbench

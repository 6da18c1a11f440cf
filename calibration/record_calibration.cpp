#include "calibration/record_calibration.h"

#include "calibration/calibration_evaluator.h"
#include "calibration/calibration_output.h"
#include "calibration/calibration_result.h"
#include "calibration/calibration_setup.h"
#include "calibration/remote_evaluation.h"
#include "calibration/chosen_point_check.h"
#include "calibration/confidence_intervals.h"
#include "calibration/evaluation_cache.h"
#include "calibration/heldout_record.h"
#include "calibration/least_squares.h"
#include "calibration/objective.h"
#include "calibration/record_objective.h"
#include "calibration/run_limits.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "common/stopwatch.h"
#include "measurement/run_split.h"

#include <cmath>
#include <filesystem>
#include <future>
#include <memory>

namespace forkbench {

namespace {

namespace fs = std::filesystem;

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

/// One target on the fit half: measured, initial, calibrated, errors, tolerance, pass.
struct TargetRow {
    const char* name;
    double measured, initial, calibrated, tolerance_pct;
    double error_pct() const { return errorPct(calibrated, measured); }
    bool pass() const { return std::fabs(error_pct()) <= tolerance_pct; }  // as targetJson's: NaN fails
};

std::vector<TargetRow> targetRows(const RecordTargets& t, const RecordObjectiveSpec& spec, const RecordFeatures& ini,
                                  const RecordFeatures& cal) {
    const RecordFeatures& m = t.fitFeatures;
    auto line = [](const RecordFeatures& f, bool pitch) {
        return f.linesFound ? (pitch ? f.pitch_hz : f.bounce_hz) : std::nan("");
    };
    return {{"pk1", m.pk1_mps2, ini.pk1_mps2, cal.pk1_mps2, spec.pk1Tolerance_pct},
            {"pk2", m.pk2_mps2, ini.pk2_mps2, cal.pk2_mps2, spec.pk2Tolerance_pct},
            {"pitch_hz", m.pitch_hz, line(ini, true), line(cal, true), spec.pitchTolerance_pct},
            {"bounce_hz", m.bounce_hz, line(ini, false), line(cal, false), spec.bounceTolerance_pct}};
}

nlohmann::json parametersJson(const ParameterMap& map, const std::vector<double>& chosen,
                              const std::vector<ParameterInterval>& intervals) {
    nlohmann::json out = nlohmann::json::array();
    const std::vector<ParameterCoordinate> c = map.coordinates(map.initialPhysical(), LinearScaling::RelativeToOrigin, 1.0);
    for (std::size_t j = 0; j < map.size(); ++j) {
        const ParameterInterval& ci = intervals[j];
        nlohmann::json row = parameterJson(map.parameters()[j], chosen[j]);
        row["ci95"] = std::isfinite(ci.standardError_z)
                          ? nlohmann::json{c[j].toPhysical(ci.lower_z), c[j].toPhysical(ci.upper_z)}
                          : nlohmann::json(nullptr);
        row["standard_error_z"] = finiteOrNull(ci.standardError_z);
        row["identifiable"] = ci.identified;
        out.push_back(std::move(row));
    }
    return out;
}

}  // namespace

CalibrationRunSummary runRecordCalibration(const CalibrationRunOptions& o) {
    const Stopwatch clock;
    auto say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    const CalibrationSetup setup = readCalibrationSetup(o);
    const MeasuredDataset& dataset = setup.dataset;
    const CalibrationSpec& spec = setup.spec;
    const RecordObjectiveSpec& rs = spec.record;
    const std::shared_ptr<const RecordTargets>& targets = setup.targets;
    const CalibrationProblem& problem = *setup.problem;
    const ParameterMap& map = problem.map();
    const std::size_t n = map.size();

    const fs::path out(o.outFolder);
    const OutputFolderLock lock = prepareCalibrationOutput(o, spec, setup.specText);
    EvaluationHistory history((out / "history.csv").string(), map.names(), false, 0);

    const std::vector<double> initial = map.initialPhysical();
    std::future<PointSimulation> initialRun =
        std::async(o.jobs >= 2 ? std::launch::async : std::launch::deferred,
                   [&] { return simulatePoint(problem, initial, true); });

    CalibrationEvaluator evaluator(problem, history, o.jobs, [&](const std::string& m) { say(m); },
                                   calibrationTaskContext(o));
    LeastSquaresProblem lsq;
    lsq.lower = map.lowerZ();
    lsq.upper = map.upperZ();
    lsq.start = map.toOptimiser(initial);
    lsq.residualCount = recordResidualCount(*targets);
    lsq.evaluate = evaluator.residualEvaluator();
    LeastSquaresSettings st;
    st.finiteDifferenceStep = spec.optimiser.finiteDifferenceStep;
    st.maxIterations = o.maxEvaluations ? std::max(1, *o.maxEvaluations / static_cast<int>(n + 1)) : rs.maxIterations;
    st.functionTolerance = rs.functionTolerance;
    st.parameterTolerance = rs.parameterTolerance;
    st.gradientTolerance = kCalibrationSettings.lmGradientTolerance;
    st.broydenUpdates = rs.broydenUpdates;
    st.progress = say;
    say("Levenberg-Marquardt on the record objective: " + std::to_string(n) + " parameters, " +
        std::to_string(lsq.residualCount) + " residuals (" + std::to_string(targets->channels.size()) + " channels x " +
        std::to_string(targets->samples.size()) + " samples, " +
        std::to_string(targets->highBand.channels.size()) + " channels x " +
        std::to_string(highBandEdges(targets->highBand.split).size() * !targets->highBand.samples.empty()) + " octaves x " +
        std::to_string(targets->highBand.samples.size()) + " envelope samples + 4 features), at most " +
        std::to_string(st.maxIterations) + " iterations, Jacobians by " + std::to_string(n) +
        " parallel finite-difference runs" +
        (st.broydenUpdates > 0 ? " followed by " + std::to_string(st.broydenUpdates) + " secant updates each" : "") +
        ", " + std::to_string(o.jobs) + " jobs");
    const LeastSquaresOutcome solved = solveLeastSquares(lsq, st);
    say("least squares: " + solved.status);
    const std::vector<double> chosen = map.toPhysical(solved.best);

    // The Jacobian at the solution for the intervals, if the solver did not form it there.
    const ResidualValue atBest = lsq.evaluate({solved.best}).at(0);  // answered from the evaluator's points
    std::vector<double> jacobian = solved.jacobianAtBest;
    int failedColumns = 0;
    if (jacobian.empty()) {
        say("finite differences at the solution for the confidence intervals");
        jacobian = finiteDifferenceJacobian(lsq, solved.best, atBest.residuals, st.finiteDifferenceStep, &failedColumns);
    }
    history.rewriteSorted();  // the rows in step order, whatever order the runs finished in
    ConfidenceSettings cs;
    cs.quantile = kCalibrationSettings.confidenceQuantile;
    cs.relativeSingularValue = spec.identifiability.relativeSingularValue;
    cs.identifiedFraction = kCalibrationSettings.identifiedIntervalFraction;
    // The residual left at the solution beyond what the runs' scatter explains is model error,
    // and it is correlated over its own length: the intervals must cover it too.
    const double misfitRatio = calcMisfitRatio(atBest.residuals, targets->noise);
    const std::vector<double> sigma = recordUncertainty(*targets, atBest.residuals);
    const std::vector<ParameterInterval> intervals =
        calcConfidenceIntervals(jacobian, lsq.residualCount, sigma, solved.best, lsq.lower, lsq.upper, cs);

    say("the initial and the calibrated model on the whole record, against both halves");
    const PointSimulation calibratedSim = simulatePoint(problem, chosen, true);
    const PointSimulation initialSim = initialRun.get();
    if (!initialSim.ok) throw ComputationError("the initial model failed: " + initialSim.failure);
    if (!calibratedSim.ok) throw ComputationError("the calibrated model failed: " + calibratedSim.failure);
    const HeldoutRecordCheck check = checkHeldoutRecord(*targets, rs, initialSim.channels, initialSim.features,
                                                        calibratedSim.channels, calibratedSim.features);

    const std::vector<TargetRow> rows = targetRows(*targets, rs, initialSim.features, calibratedSim.features);
    nlohmann::json targetsJson = nlohmann::json::object();
    std::vector<std::string> failedTargets, warnings = targets->notes;
    for (const TargetRow& r : rows) {
        targetsJson[r.name] = targetJson(r.measured, r.initial, r.calibrated, r.tolerance_pct);
        if (!r.pass()) failedTargets.push_back(r.name);
    }
    const bool patternOk = check.fitCalibrated.patternMatches;
    targetsJson["pattern"] = {{"measured_pitch_above_bounce", targets->fitFeatures.pitchAboveBounce()},
                              {"initial_matches", check.fitInitial.patternMatches},
                              {"calibrated_matches", patternOk},
                              {"pass", patternOk}};
    if (!patternOk) failedTargets.push_back("pattern");
    for (const std::string& f : failedTargets)
        warnings.push_back("failed on target " + f + ": outside its tolerance after the fit");
    if (check.worse) warnings.insert(warnings.begin(), "the calibrated model is " + check.verdict);
    if (!solved.converged) warnings.push_back("the least squares did not converge: " + solved.status);
    if (solved.failedColumns + failedColumns > 0)
        warnings.push_back(std::to_string(solved.failedColumns + failedColumns) +
                           " finite-difference runs failed (those Jacobian columns were zero)");
    std::vector<std::string> unfixed;
    for (std::size_t j = 0; j < n; ++j)
        if (!intervals[j].identified) unfixed.push_back(map.parameters()[j].name);
    if (!unfixed.empty()) {
        std::string list;
        for (const auto& u : unfixed) list += (list.empty() ? "" : ", ") + u;
        warnings.push_back("the data do not fix " + std::to_string(unfixed.size()) + " of " + std::to_string(n) +
                           " parameters (95 % interval wider than half the bound range): " + list);
    }

    const int evaluations = static_cast<int>(evaluator.points().size());
    const nlohmann::json result = {
        {"algorithm", "lm"},
        {"objective", "record"},
        {"evaluations", evaluations},
        {"feasible", true},
        {"converged", solved.converged},
        {"targets_failed", failedTargets},
        {"problem",
         {{"targets", lsq.residualCount},
          {"unknowns", n},
          {"note", "least squares of the low-passed FL/RL/CH records and of pk1, pk2 and both body lines on the odd "
                   "runs' average; the even runs are held out"}}},
        {"solver",
         {{"method", "Levenberg-Marquardt trust region (Ceres Solver), bounds by projection, forward differences of " +
                         formatNumber(st.finiteDifferenceStep) + " in optimiser coordinates, columns in parallel" +
                         (st.broydenUpdates > 0 ? ", each followed by up to " + std::to_string(st.broydenUpdates) +
                                                      " Broyden secant updates (a convergence on one confirmed by finite differences)"
                                                : "")},
          {"status", solved.status},
          {"iterations", solved.iterations},
          {"successful_steps", solved.successfulSteps},
          {"jacobians", solved.jacobians},
          {"secant_jacobians", solved.secantJacobians},
          {"broyden_updates", st.broydenUpdates},
          {"confirming_restarts", solved.restarts},
          {"initial_cost", solved.initialCost},
          {"final_cost", solved.finalCost},
          {"max_iterations", st.maxIterations},
          {"function_tolerance", st.functionTolerance},
          {"parameter_tolerance", st.parameterTolerance}}},
        {"parameters", parametersJson(map, chosen, intervals)},
        {"targets", targetsJson},
        {"record", heldoutRecordJson(check, *targets, rs)},
        {"heldout_worse", check.worse},
        {"verdict", check.verdict},
        {"identifiability",
         {{"method", "sandwich covariance (J^T J)^+ J^T diag(sigma^2) J (J^T J)^+ at the solution; per record "
                     "sample sigma is the larger of the odd runs' scatter (inflated for the low-pass's correlation) "
                     "and the channel's RMS misfit at the solution inflated by the misfit's own correlation length, "
                     "per feature the larger of its scatter and its misfit; 95 % intervals; identified when the "
                     "interval spans less than half the bound range"},
          {"fit_runs", targets->fitRuns},
          {"misfit_ratio", misfitRatio}}},
        {"warnings", warnings}};

    CalibrationProvenance provenance{"record", "lm", dataset.test.name, {}};
    for (const auto& ci : intervals) provenance.identified.push_back(ci.identified);
    writeCalibratedVehicle(o.vehicleFile, map, chosen,
                           " Calibrated by forkbench calibrate (lm, record objective) on " + dataset.test.name + ".",
                           provenance, (out / "vehicle.calibrated.json").string());
    writeJsonFile((out / "calibration.json").string(), result);

    CalibrationRunSummary s;
    s.feasible = true;
    s.evaluations = evaluations;
    s.simulated = evaluator.simulated();
    s.reused = evaluator.reused();
    s.pk1Error_pct = rows[0].error_pct();
    s.pk2Error_pct = rows[1].error_pct();
    s.pitchError_pct = rows[2].error_pct();
    s.bounceError_pct = rows[3].error_pct();
    s.status = solved.status;
    s.heldoutWorse = check.worse;
    s.verdict = check.verdict;
    s.failedTargets = failedTargets;
    s.wallTime_s = clock.elapsed_s();
    writeJsonFile((out / "timing.json").string(),
                  {{"wall_time_s", s.wallTime_s},
                   {"steps", evaluator.integratorSteps() + initialSim.steps + calibratedSim.steps},
                   {"evaluations", evaluations},
                   {"simulated", s.simulated},
                   {"reused_from_history", s.reused},
                   {"jobs", o.jobs}});
    return s;
}

}  // namespace forkbench

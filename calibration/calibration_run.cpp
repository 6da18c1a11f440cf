#include "calibration/run_limits.h"
#include "calibration/calibration_run.h"
#include "bench/vehicle_file.h"

#include "calibration/calibration_evaluator.h"
#include "calibration/evaluation_cache.h"
#include "calibration/identifiability.h"
#include "measurement/measured_dataset.h"
#include "calibration/objective.h"
#include "calibration/optimizer.h"
#include "calibration/parameter_map.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "common/parallel_for.h"
#include "common/stopwatch.h"
#include "common/json_input.h"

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

double errorPct(double value, double measured) { return 100.0 * (value - measured) / measured; }

nlohmann::json targetJson(double measured, double initial, double calibrated, double tolerance_pct) {
    const double e = errorPct(calibrated, measured);
    return {{"measured", measured},
            {"initial", initial},
            {"calibrated", calibrated},
            {"initial_error_pct", errorPct(initial, measured)},
            {"error_pct", e},
            {"tolerance_pct", tolerance_pct},
            {"pass", std::fabs(e) <= tolerance_pct}};
}

nlohmann::json identifiabilityJson(const IdentifiabilityReport& r,
                                   const std::vector<std::vector<double>>* jacobian = nullptr) {
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t j = 0; j < r.parameters.size(); ++j)
        parameters.push_back({{"name", r.parameters[j]}, {"sensitivity", r.sensitivity[j]},
                              {"identifiable", static_cast<bool>(r.identifiable[j])}});
    auto finiteOrNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    nlohmann::json j = {{"rows", r.rows},
            {"singular_values", r.singularValues},
            {"rank", r.rank},
            {"condition_number", finiteOrNull(r.condition)},
            {"full_condition_number", finiteOrNull(r.fullCondition)},
            {"parameters", parameters},
            {"warnings", r.warnings}};
    if (jacobian) j["jacobian"] = *jacobian;
    return j;
}

struct PointSimulation {
    bool ok = false;
    std::string failure;
    TargetValues targets;
    std::vector<double> residuals;
    long steps = 0;
};

PointSimulation simulatePoint(const CalibrationProblem& problem, const std::vector<double>& physical, bool whole) {
    PointSimulation p;
    try {
        const SimulationOutcome o = problem.simulate(physical, whole);
        p.targets = problem.targetsOf(o);
        p.residuals = problem.signalResiduals(o.run.channels);
        p.steps = o.run.steps;
        p.ok = true;
    } catch (const ComputationError& e) {
        p.failure = e.what();
    }
    return p;
}

void removeIfExists(const fs::path& p) {
    std::error_code ec;
    fs::remove(p, ec);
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

    // Inputs fingerprint: --resume continues only the same problem.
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
    OptimizerSettings st;
    st.maxEvaluations = o.maxEvaluations ? *o.maxEvaluations : spec.optimiser.maxEvaluations;
    st.initialStep = spec.optimiser.initialStep;
    st.xTolerance = spec.optimiser.xTolerance;
    st.finiteDifferenceStep = spec.optimiser.finiteDifferenceStep;
    st.population = spec.optimiser.population;
    st.multistartSamples = spec.optimiser.multistartSamples;
    st.multistartStarts = spec.optimiser.multistartStarts;
    st.seed = spec.optimiser.seed;
    if (kind == ObjectiveKind::Published && spec.optimiser.stopPk1Error_pct > 0)
        st.stopValue = std::pow(spec.optimiser.stopPk1Error_pct / 100.0, 2);
    say(optimizer->name() + " on the " + objectiveName(kind) + " objective: " + std::to_string(n) +
        " parameters, at most " + std::to_string(st.maxEvaluations) + " evaluations, " + std::to_string(o.jobs) +
        " jobs");
    const OptimizerOutcome outcome = optimizer->minimize(op, st);
    history.rewriteSorted();

    // Keep the best evaluation ourselves; re-check the returned point.
    const HistoryRow chosen = evaluator.best();
    const std::vector<double> returnedPhysical = map.toPhysical(outcome.returned);
    bool returnedFeasible = false, returnedKnown = false;
    for (const HistoryRow& r : evaluator.points())
        if (r.physical == returnedPhysical) {
            returnedKnown = true;
            returnedFeasible = r.evaluation.feasible();
        }
    say("optimiser: " + outcome.status + "; best evaluation: stream " + std::to_string(chosen.stream) + " step " +
        std::to_string(chosen.step) + (chosen.evaluation.feasible() ? " (feasible)" : " (infeasible)"));

    // The whole record at the chosen point, and the identifiability differences, in parallel.
    const double h = spec.optimiser.finiteDifferenceStep;
    const std::vector<double> zChosen = map.toOptimiser(chosen.physical);
    const std::vector<double> lowerZ = map.lowerZ(), upperZ = map.upperZ();
    std::vector<double> steps(n);
    std::vector<std::function<PointSimulation()>> tasks;
    tasks.push_back([&] { return simulatePoint(problem, chosen.physical, true); });
    tasks.push_back([&] { return simulatePoint(problem, chosen.physical, false); });
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<double> z = zChosen;
        steps[j] = z[j] + h <= upperZ[j] ? h : -h;
        z[j] += steps[j];
        const std::vector<double> x = map.toPhysical(z);
        tasks.push_back([&problem, x] { return simulatePoint(problem, x, false); });
    }
    say("re-checking the chosen point on the whole record and " + std::to_string(n + 1) +
        " finite-difference runs for identifiability");
    std::vector<PointSimulation> runs(tasks.size());
    parallelFor(tasks.size(), o.jobs, [&](std::size_t i) { runs[i] = tasks[i](); });
    const PointSimulation initialSim = initialRun.get();
    if (!initialSim.ok) throw ComputationError("the initial model failed: " + initialSim.failure);
    const PointSimulation& verified = runs[0];
    if (!verified.ok) throw ComputationError("the chosen point failed on the whole record: " + verified.failure);

    std::vector<std::string> warnings;
    std::vector<std::vector<double>> jPublished(3, std::vector<double>(n, 0.0)), jSignal;
    const PointSimulation& base = runs[1];
    if (base.ok) {
        jSignal.assign(base.residuals.size(), std::vector<double>(n, 0.0));
        for (std::size_t j = 0; j < n; ++j) {
            const PointSimulation& r = runs[j + 2];
            if (!r.ok) {
                warnings.push_back("identifiability: the run with " + map.names()[j] + " changed failed: " + r.failure);
                continue;
            }
            const double t0[3] = {base.targets.pk1_mps2, base.targets.pk2_mps2, base.targets.pitch_hz};
            const double t1[3] = {r.targets.pk1_mps2, r.targets.pk2_mps2, r.targets.pitch_hz};
            for (int i = 0; i < 3; ++i) jPublished[i][j] = (t1[i] - t0[i]) / std::fabs(t0[i]) / steps[j];
            for (std::size_t k = 0; k < base.residuals.size(); ++k)
                jSignal[k][j] = (r.residuals[k] - base.residuals[k]) / steps[j];
        }
    } else {
        warnings.push_back("identifiability: the short-record run at the chosen point failed: " + base.failure);
    }
    const IdentifiabilityReport idPublished =
        analyseIdentifiability(jPublished, {"pk1", "pk2", "pitch_hz"}, map.names(), spec.identifiability);
    std::optional<IdentifiabilityReport> idSignal;
    if (!jSignal.empty())
        idSignal = analyseIdentifiability(jSignal,
                                          {std::to_string(jSignal.size()) + " normalised residual samples of " +
                                           std::to_string(spec.signal.channels.size()) + " channels"},
                                          map.names(), spec.identifiability);
    const IdentifiabilityReport& idUsed = kind == ObjectiveKind::Signal && idSignal ? *idSignal : idPublished;

    // The published acceptance on the whole record.
    const TargetTolerances& tol = spec.tolerances;
    const TargetValues& cal = verified.targets;
    const TargetValues& ini = initialSim.targets;
    const double ePk1 = errorPct(cal.pk1_mps2, measured.pk1_mps2);
    const double ePk2 = errorPct(cal.pk2_mps2, measured.pk2_mps2);
    const double ePitch = errorPct(cal.pitch_hz, measured.pitch_hz);
    const bool feasible = std::fabs(ePk2) <= tol.pk2_pct && std::fabs(ePitch) <= tol.pitch_pct;
    if (!returnedKnown || !returnedFeasible)
        warnings.push_back("the optimiser's returned point was " +
                           std::string(returnedKnown ? "infeasible" : "not among the evaluations") +
                           ": the best feasible evaluation kept by forkbench is reported instead");
    if (std::fabs(ePk1) > tol.pk1_pct)
        warnings.push_back("pk1 misses its tolerance: the objective could not be brought within " +
                           formatNumber(tol.pk1_pct) + " %");
    for (const auto& w : idUsed.warnings) warnings.push_back(w);

    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t j = 0; j < n; ++j) {
        const BoundParameter& p = map.parameters()[j];
        parameters.push_back({{"name", p.name},
                              {"unit", p.unit},
                              {"scale", p.scale == ParameterScale::Log ? "log" : "linear"},
                              {"initial", p.initial},
                              {"calibrated", chosen.physical[j]},
                              {"lower", p.lower},
                              {"upper", p.upper},
                              {"change_pct", errorPct(chosen.physical[j], p.initial)},
                              {"identifiable", static_cast<bool>(idUsed.identifiable[j])}});
    }
    const int evaluations = static_cast<int>(evaluator.points().size());
    nlohmann::json result = {
        {"algorithm", o.algorithm},
        {"objective", objectiveName(kind)},
        {"evaluations", evaluations},
        {"feasible", feasible},
        {"problem",
         {{"targets", 3},
          {"unknowns", n},
          {"note", "The published problem (eq. 3-4) has 3 targets (pk1 as the objective, pk2 and the pitch frequency "
                   "as constraints) for " + std::to_string(n) +
                   " unknowns: it is underdetermined, and the data fix at most 3 independent parameter combinations "
                   "(see identifiability). The signal objective uses whole channels, with the same constraints."}}},
        {"parameters", parameters},
        {"targets",
         {{"pk1", targetJson(measured.pk1_mps2, ini.pk1_mps2, cal.pk1_mps2, tol.pk1_pct)},
          {"pk2", targetJson(measured.pk2_mps2, ini.pk2_mps2, cal.pk2_mps2, tol.pk2_pct)},
          {"pitch_hz", targetJson(measured.pitch_hz, ini.pitch_hz, cal.pitch_hz, tol.pitch_pct)}}},
        {"signal_residual", {{"channels", spec.signal.channels},
                             {"window_s", {measured.windows.frontImpact_s + spec.signal.beginAfterFrontImpact_s,
                                           measured.windows.rearImpact_s + spec.signal.endAfterRearImpact_s}},
                             {"initial", ini.signalResidual},
                             {"calibrated", cal.signalResidual}}},
        {"optimiser",
         {{"status", outcome.status},
          {"converged", outcome.converged},
          {"max_evaluations", st.maxEvaluations},
          {"stop_pk1_error_pct", kind == ObjectiveKind::Published ? spec.optimiser.stopPk1Error_pct : 0.0},
          {"constraint_tolerance_pct",
           kind == ObjectiveKind::Signal
               ? nlohmann::json{{"pk2", spec.optimiser.pk2ConstraintTolerance_pct},
                                {"pitch_hz", spec.optimiser.pitchConstraintTolerance_pct},
                                {"pk1", spec.optimiser.pk1ConstraintTolerance_pct}}
               : nlohmann::json{{"pk2", spec.optimiser.pk2ConstraintTolerance_pct},
                                {"pitch_hz", spec.optimiser.pitchConstraintTolerance_pct}}},
          {"chosen_stream", chosen.stream},
          {"chosen_step", chosen.step},
          {"chosen_objective", chosen.evaluation.objective},
          {"returned_point_feasible", returnedKnown && returnedFeasible},
          {"returned_point_is_chosen", returnedPhysical == chosen.physical}}},
        {"identifiability",
         {{"at", "calibrated point, forward differences of " + formatNumber(h) + " in optimiser coordinates"},
          {"published", identifiabilityJson(idPublished, &jPublished)},
          {"signal", idSignal ? identifiabilityJson(*idSignal) : nlohmann::json(nullptr)}}},
        {"warnings", warnings},
        {"measured", {{"t_pk1_s", measured.t_pk1_s}, {"t_pk2_s", measured.t_pk2_s}}}};

    CalibrationRunSummary summary;
    summary.feasible = feasible;
    summary.evaluations = evaluations;
    summary.simulated = evaluator.simulated();
    summary.reused = evaluator.reused();
    summary.pk1Error_pct = ePk1;
    summary.pk2Error_pct = ePk2;
    summary.pitchError_pct = ePitch;
    summary.status = outcome.status;
    long allSteps = evaluator.integratorSteps() + initialSim.steps;
    for (const auto& r : runs) allSteps += r.steps;
    summary.wallTime_s = clock.elapsed_s();
    writeJsonFile((out / "timing.json").string(),
                  {{"wall_time_s", summary.wallTime_s}, {"steps", allSteps}, {"evaluations", evaluations},
                   {"simulated", summary.simulated}, {"reused_from_history", summary.reused}, {"jobs", o.jobs}});
    if (!feasible) {
        writeJsonFile((out / "calibration.infeasible.json").string(), result);
        std::ostringstream msg;
        msg << "calibration infeasible on the whole record: pk2 error " << ePk2 << " % (tolerance " << tol.pk2_pct
            << " %), pitch error " << ePitch << " % (tolerance " << tol.pitch_pct << " %); details in "
            << (out / "calibration.infeasible.json").string();
        throw ComputationError(msg.str());
    }
    nlohmann::json calibratedVehicle = readVehicleJsonInlined(o.vehicleFile);
    map.applyToJson(calibratedVehicle, chosen.physical);
    calibratedVehicle["description"] = calibratedVehicle.value("description", std::string()) +
                                       " Calibrated by forkbench calibrate (" + o.algorithm + ", " +
                                       objectiveName(kind) + " objective) on " + dataset.test.name + ".";
    const std::string vehicleOut = (out / "vehicle.calibrated.json").string();
    writeJsonFile(vehicleOut, calibratedVehicle);
    readVehicleSpec(vehicleOut);  // the written file must read back
    writeJsonFile((out / "calibration.json").string(), result);
    return summary;
}

}  // namespace forkbench

#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_settings.h"
#include "diagnosis/remote_candidate_evaluation.h"
#include "diagnosis/screening_refinement.h"
#include "bench/extensions/model_extension.h"
#include "calibration/optimizer.h"
#include "measurement/simulation.h"
#include "common/errors.h"
#include "common/parallel_for.h"
#include "common/remote_work.h"
#include "common/number_format.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace forkbench {

namespace {
// Objective of a failed simulation: far above any residual of a running model, (m/s^2)^2.
constexpr double kFailureObjective = 1e6;

}  // namespace

CandidateModel::CandidateModel(const VehicleSpec& base, const ParameterMap& baseMap, std::vector<double> warmStart,
                               std::string extension, std::size_t addedFromMap, bool warmBase)
    : base_(base),
      baseMap_(baseMap),
      extension_(std::move(extension)),
      warmStart_(warmStart),
      addedFromMap_(addedFromMap),
      warmBase_(warmBase) {
    const bool warm = warmBase || !extension_.empty() || addedFromMap > 0;
    coordinates_ =
        baseMap.coordinates(warmStart, LinearScaling::QuarterRange, warm ? kDiagnosisSettings.warmBaseUnit : 1.0);
    const std::size_t firstAdded = baseMap.size() - std::min(addedFromMap, baseMap.size());
    const std::vector<ParameterCoordinate> addedCoordinates =
        addedFromMap > 0 ? baseMap.coordinates(warmStart, LinearScaling::QuarterRange, 1.0) : coordinates_;
    for (std::size_t i = 0; i < baseMap.size(); ++i) {
        const BoundParameter& b = baseMap.parameters()[i];
        DiagnosisParameter p;
        p.name = b.name;
        p.initial = warmStart.at(i);
        p.lower = b.lower;
        p.upper = b.upper;
        p.logScale = b.scale == ParameterScale::Log;
        if (i >= firstAdded) {
            p.extension = true;  // added: counted, screened, unit 1
            p.catalogueDefault = p.initial;
            coordinates_[i] = addedCoordinates[i];
        }
        parameters_.push_back(p);
    }
    if (!extension_.empty()) {
        const ModelExtension& ext = findExtension(extension_);
        const std::map<std::string, double> neutral = ext.neutralValues(base);
        for (const ExtensionParameter& e : ext.parameters()) {
            DiagnosisParameter p;
            p.name = extension_ + "." + e.name;
            p.key = e.name;
            p.catalogueDefault = e.defaultValue;
            const auto n = neutral.find(e.name);
            p.initial = n == neutral.end() ? e.defaultValue : std::clamp(n->second, e.lower, e.upper);
            p.lower = e.lower;
            p.upper = e.upper;
            p.logScale = e.logScale;
            p.extension = true;
            parameters_.push_back(p);
            coordinates_.emplace_back(p.logScale ? ParameterScale::Log : ParameterScale::Linear, p.initial, p.lower,
                                      p.upper, LinearScaling::QuarterRange);
        }
    }
    vehicle(initialPhysical());  // throws InputError if the extension does not apply
}

nlohmann::json CandidateModel::recipe() const {
    nlohmann::json parameters = nlohmann::json::array();
    for (const BoundParameter& b : baseMap_.parameters())
        parameters.push_back({{"name", b.name},
                              {"lower", b.lower},
                              {"upper", b.upper},
                              {"scale", b.scale == ParameterScale::Log ? "log" : "linear"}});
    return {{"base_parameters", parameters},
            {"warm_start", warmStart_},
            {"extension", extension_},
            {"added_from_map", addedFromMap_},
            {"warm_base", warmBase_}};
}

std::string CandidateModel::label() const {
    if (!extension_.empty()) return extension_;
    const int added = addedParameterCount();
    return added ? "control_" + std::to_string(added) : "base";
}

std::vector<std::string> CandidateModel::names() const {
    std::vector<std::string> n;
    for (const auto& p : parameters_) n.push_back(p.name);
    return n;
}

int CandidateModel::addedParameterCount() const {
    int n = 0;
    for (const auto& p : parameters_) n += p.extension ? 1 : 0;
    return n;
}

std::vector<double> CandidateModel::initialPhysical() const {
    std::vector<double> x;
    for (const auto& p : parameters_) x.push_back(p.initial);
    return x;
}

std::vector<double> CandidateModel::toPhysical(const std::vector<double>& z) const {
    return forkbench::toPhysical(coordinates_, z);
}

std::vector<double> CandidateModel::toOptimiser(const std::vector<double>& x) const {
    return forkbench::toOptimiser(coordinates_, x);
}

std::vector<double> CandidateModel::lowerBounds() const { return lowerZ(coordinates_); }
std::vector<double> CandidateModel::upperBounds() const { return upperZ(coordinates_); }

std::vector<std::vector<double>> screeningDesign(const CandidateModel& model) {
    const std::vector<double> warmNeutral = model.initialPhysical();  // z = 0
    std::vector<std::vector<double>> design = {model.toOptimiser(warmNeutral)};
    if (model.addedParameterCount() == 0) return design;
    const std::vector<double> lower = model.lowerBounds(), upper = model.upperBounds();
    // At one base start: the typical effect, then each added parameter alone at each level.
    auto addAroundTypical = [&](std::vector<double> typical) {
        for (std::size_t i = 0; i < typical.size(); ++i)
            if (model.parameters()[i].extension) typical[i] = model.parameters()[i].catalogueDefault;
        const std::vector<double> zTypical = model.toOptimiser(typical);
        design.push_back(zTypical);
        for (std::size_t i = 0; i < zTypical.size(); ++i) {
            if (!model.parameters()[i].extension) continue;
            for (double level : kDiagnosisSettings.screeningLevels) {
                std::vector<double> z = zTypical;
                z[i] = lower[i] + level * (upper[i] - lower[i]);
                design.push_back(z);
            }
        }
    };
    addAroundTypical(warmNeutral);
    std::vector<double> fileNeutral = warmNeutral;
    const std::vector<double> fileValues = model.baseMap().initialPhysical();
    std::copy(fileValues.begin(), fileValues.end(), fileNeutral.begin());
    design.push_back(model.toOptimiser(fileNeutral));
    addAroundTypical(fileNeutral);
    return design;
}

ExtensionSetting CandidateModel::setting(const std::vector<double>& physical) const {
    ExtensionSetting s;
    s.id = extension_;
    if (extension_.empty()) return s;  // the base model or a control
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        if (parameters_[i].extension) s.values[parameters_[i].key] = physical[i];
    return s;
}

VehicleSpec CandidateModel::vehicle(const std::vector<double>& physical) const {
    const std::vector<double> basePart(physical.begin(), physical.begin() + static_cast<long>(baseMap_.size()));
    VehicleSpec v = baseMap_.apply(base_, basePart);
    if (!extension_.empty()) {
        std::vector<ExtensionSetting> settings = {setting(physical)};
        applyExtensions(v, settings, "diagnosis candidate " + extension_);
    }
    return v;
}

Evaluation evaluateCandidate(const CandidateModel& model, const DiagnosisData& data,
                             const std::vector<double>& physical, long stepBudget) {
    if (std::optional<Evaluation> remote = evaluateOnWorkerRank(model, data, physical, stepBudget)) return *remote;
    const Stopwatch clock;
    Evaluation e;
    try {
        SimulationOptions options;
        options.computeModes = false;
        options.bump.maxSteps = stepBudget;
        const SimulationOutcome o = simulateBumpTest(model.vehicle(physical), data.evalTest, options);
        const BandSplit bands = modelBands(data, o.run.channels);
        e.objective = bandResidualMeanSquare(data, bands, data.fitBands);
        e.values.signalResidual = bandResidualMeanSquare(data, bands, data.heldoutBands);
        e.values.pk1_mps2 = o.pk1.value_mps2;
        e.values.pk2_mps2 = o.pk2.value_mps2;
        e.values.pitch_hz = o.pitchModal_hz;
        e.steps = o.run.steps;
        e.ok = std::isfinite(e.objective);
        if (!e.ok) e.failure = "the residual is not finite";
    } catch (const ComputationError& err) {
        e.ok = false;
        e.failure = err.what();
    }
    if (!e.ok) e.objective = kFailureObjective;
    // The diagnosis fit has no constraints: both constraint columns of history.csv hold 0.
    e.constraints = {0.0, 0.0};
    e.wall_s = clock.elapsed_s();
    return e;
}

CandidateFit fitCandidate(const CandidateModel& model, const DiagnosisData& data, const CandidateFitOptions& options) {
    EvaluationHistory history(options.historyFile, model.names(), options.resume);
    CandidateFit fit;
    bool haveBest = false;
    HistoryRow best;
    long step = 0;
    const std::string label = model.label();

    // A point's row: from history.csv, or simulated (here or on a worker rank). Thread-safe.
    auto simulateRow = [&](const std::vector<double>& z, long atStep) {
        const std::vector<double> x = model.toPhysical(z);
        std::pair<HistoryRow, bool> found;  // the row, and whether history.csv had it
        if (auto row = history.find(x)) {
            found = {*row, true};
        } else {
            found.first.stream = 0;
            found.first.step = atStep;
            found.first.physical = x;
            found.first.evaluation = evaluateCandidate(model, data, x, options.stepBudget);
            history.append(found.first);
        }
        return found;
    };
    // The fit's bookkeeping of a row, in the order of the points.
    auto account = [&](const std::pair<HistoryRow, bool>& found) {
        const HistoryRow& row = found.first;
        ++(found.second ? fit.reused : fit.simulated);
        ++step;
        const Evaluation& e = row.evaluation;
        if (!e.ok) ++fit.failed;
        fit.steps += e.steps;
        if (e.ok) fit.maxEvaluationSteps = std::max(fit.maxEvaluationSteps, e.steps);
        if (e.ok && (!haveBest || e.objective < best.evaluation.objective)) {
            best = row;
            haveBest = true;
        }
        if (options.progress) {
            std::ostringstream msg;
            msg << label << " #" << step << ": fit rms " << formatSignificant(std::sqrt(e.objective), 6) << " m/s^2"
                << (e.ok ? "" : " (failed: " + e.failure + ")") << ", best "
                << formatSignificant(std::sqrt(best.evaluation.objective), 6);
            options.progress(msg.str());
        }
        PointValue v;
        v.objective = e.objective;
        return v;
    };
    auto evaluateOne = [&](const std::vector<double>& z) { return account(simulateRow(z, step)); };

    OptimizerProblem problem;
    const std::vector<double> x0 = model.initialPhysical();
    problem.lower = model.lowerBounds();
    problem.upper = model.upperBounds();
    // The local fit starts from the best point of the screening (the first of equals).
    double bestScreened = INFINITY;
    // The screening's points are independent: with worker ranks they run at once (a fit of
    // its own is serial, and a diagnosis has fewer candidates than a cluster has threads);
    // on this machine's threads the candidates already fill --jobs. Accounted in design
    // order either way, so the fit is the same.
    const std::vector<std::vector<double>> design = screeningDesign(model);
    std::vector<std::pair<HistoryRow, bool>> screened(design.size());
    const long firstStep = step;
    // A point the design repeats is simulated once; its repeats read it back, as from
    // history.csv in a serial run.
    std::vector<std::size_t> first(design.size());
    std::vector<std::size_t> distinct;
    for (std::size_t i = 0; i < design.size(); ++i) {
        first[i] = static_cast<std::size_t>(std::find(design.begin(), design.end(), design[i]) - design.begin());
        if (first[i] == i) distinct.push_back(i);
    }
    parallelFor(distinct.size(), RemoteWork::active() ? simulationThreads(1) : 1, [&](std::size_t k) {
        const std::size_t i = distinct[k];
        screened[i] = simulateRow(design[i], firstStep + static_cast<long>(i));
    });
    for (std::size_t i = 0; i < design.size(); ++i)
        if (first[i] != i) screened[i] = {screened[first[i]].first, true};
    // Every screened point, kept for the refinement of its lines.
    std::vector<ScreenedPoint> tried;
    auto keep = [&](const std::vector<double>& z, double objective) {
        tried.push_back({z, objective});
        if (objective < bestScreened) {
            bestScreened = objective;
            problem.start = z;
        }
    };
    for (std::size_t i = 0; i < design.size(); ++i) keep(design[i], account(screened[i]).objective);
    // The screening's lines refined (screening_refinement.h): each pass tries, line by line,
    // the parabola's vertex where it predicts a point better than the best so far.
    std::vector<std::size_t> addedAxes;
    for (std::size_t i = 0; i < model.parameters().size(); ++i)
        if (model.parameters()[i].extension) addedAxes.push_back(i);
    const auto lines = screeningLines(tried, addedAxes);
    for (int pass = 0; pass < kDiagnosisSettings.screeningRefinements; ++pass)
        for (const auto& [through, axis] : lines) {
            const auto vertex = parabolicLineVertex(tried, through, axis, bestScreened, options.xTolerance);
            if (vertex) keep(vertex->z, evaluateOne(vertex->z).objective);
        }
    problem.constraintCount = 0;
    problem.jobs = 1;
    problem.evaluate = [&](int, const std::vector<std::vector<double>>& points) {
        std::vector<PointValue> out;
        for (const auto& z : points) out.push_back(evaluateOne(z));
        return out;
    };
    if (x0.empty()) {
        fit.status = "no parameters";  // its one point was the screening
    } else {
        OptimizerSettings settings;
        settings.maxEvaluations = options.maxEvaluations;
        settings.initialStep = options.initialStep;
        settings.xTolerance = options.xTolerance;
        const OptimizerOutcome outcome = makeOptimizer("cobyla")->minimize(problem, settings);
        fit.status = outcome.status;
        if (options.polishEvaluations > 0 && haveBest) {
            // From its best point with a warm start's first step: in the residual's narrow
            // valleys (DiagnosisSettings::warmBaseUnit), a first step of 0.5 ends before it has found their floor.
            problem.start = model.toOptimiser(best.physical);
            settings.maxEvaluations = options.polishEvaluations;
            settings.initialStep = options.initialStep * kDiagnosisSettings.warmBaseUnit;
            settings.xTolerance = options.xTolerance * kDiagnosisSettings.warmBaseUnit;
            fit.status += "; polish: " + makeOptimizer("cobyla")->minimize(problem, settings).status;
        }
    }
    history.rewriteSorted();
    if (!haveBest)
        throw ComputationError("diagnosis: every simulation of " + label + " failed (see " + options.historyFile + ")");
    fit.physical = best.physical;
    fit.fitMeanSquare = best.evaluation.objective;
    fit.evaluations = static_cast<int>(step);
    return fit;
}

}  // namespace forkbench

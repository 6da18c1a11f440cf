#include "calibration/diagnosis_candidate.h"
#include "bench/extensions/model_extension.h"
#include "calibration/optimizer.h"
#include "calibration/simulation.h"
#include "common/errors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

namespace forkbench {

namespace {
// Objective of a failed simulation: far above any residual of a running model, (m/s^2)^2.
constexpr double kFailureObjective = 1e6;

std::string number(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}
/// Screening before the local fit. The candidate starts neutral (the base model's fit,
/// z = 0), but a local optimiser from there cannot find an effect whose size lies decades
/// away (a bending mode at 40 Hz, play of 1 mm). So the local fit starts from the best of:
/// the neutral point, the catalogue's typical effect, and that typical effect with each
/// added parameter alone moved to the first and third quartile of its range (optimiser
/// coordinates, so log-scaled ones at a geometric quartile). Around the typical effect, not
/// the neutral point: from neutral, some parameters do nothing (play does not matter to a
/// battery held by friction). Both again from the vehicle file's base values instead of the
/// warm start. 4 + 2k simulations for k added parameters.
std::vector<double> screenExtension(const CandidateModel& model, const std::vector<double>& lower,
                                    const std::vector<double>& upper,
                                    const std::function<PointValue(const std::vector<double>&)>& evaluate) {
    std::vector<double> best(lower.size(), 0.0);
    if (model.addedParameterCount() == 0) return best;
    double bestObjective = evaluate(best).objective;
    auto consider = [&](const std::vector<double>& z) {
        const double objective = evaluate(z).objective;
        if (objective < bestObjective) {
            bestObjective = objective;
            best = z;
        }
    };
    std::vector<double> typical = model.initialPhysical();
    for (std::size_t i = 0; i < typical.size(); ++i)
        if (model.parameters()[i].extension) typical[i] = model.parameters()[i].catalogueDefault;
    const std::vector<double> zTypical = model.toOptimiser(typical);
    consider(zTypical);
    // The warm start's base values were bent to make up for the missing effect; the truck's
    // nominal ones (the vehicle file's) are the other natural start, with the extension
    // neutral and typical.
    std::vector<double> nominal = model.initialPhysical(), nominalTypical = typical;
    const std::vector<double> fileValues = model.baseMap().initialPhysical();
    for (std::size_t i = 0; i < fileValues.size(); ++i) nominal[i] = nominalTypical[i] = fileValues[i];
    consider(model.toOptimiser(nominal));
    consider(model.toOptimiser(nominalTypical));
    for (std::size_t i = 0; i < lower.size(); ++i) {
        if (!model.parameters()[i].extension) continue;
        for (double quartile : {0.25, 0.75}) {
            std::vector<double> z = zTypical;
            z[i] = lower[i] + quartile * (upper[i] - lower[i]);
            consider(z);
        }
    }
    return best;
}

}  // namespace

CandidateModel::CandidateModel(const VehicleSpec& base, const ParameterMap& baseMap, std::vector<double> warmStart,
                               std::string extension)
    : base_(base), baseMap_(baseMap), extension_(std::move(extension)) {
    for (std::size_t i = 0; i < baseMap.size(); ++i) {
        const BoundParameter& b = baseMap.parameters()[i];
        DiagnosisParameter p;
        p.name = b.name;
        p.initial = warmStart.at(i);
        p.lower = b.lower;
        p.upper = b.upper;
        p.logScale = b.scale == ParameterScale::Log;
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
        }
    }
    vehicle(initialPhysical());  // throws InputError if the extension does not apply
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
    std::vector<double> x(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) {
        const DiagnosisParameter& p = parameters_[i];
        const double v = p.logScale ? p.initial * std::exp(z[i]) : p.initial + z[i] * (p.upper - p.lower) / 4.0;
        x[i] = std::min(p.upper, std::max(p.lower, v));
    }
    return x;
}

std::vector<double> CandidateModel::toOptimiser(const std::vector<double>& x) const {
    std::vector<double> z(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const DiagnosisParameter& p = parameters_[i];
        z[i] = p.logScale ? std::log(x[i] / p.initial) : (x[i] - p.initial) / ((p.upper - p.lower) / 4.0);
    }
    return z;
}

ExtensionSetting CandidateModel::setting(const std::vector<double>& physical) const {
    ExtensionSetting s;
    s.id = extension_;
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
    const auto start = std::chrono::steady_clock::now();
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
    e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

CandidateFit fitCandidate(const CandidateModel& model, const DiagnosisData& data, const CandidateFitOptions& options) {
    EvaluationHistory history(options.historyFile, model.names(), options.resume);
    CandidateFit fit;
    bool haveBest = false;
    HistoryRow best;
    long step = 0;
    const std::string label = model.extension().empty() ? "base" : model.extension();

    std::function<PointValue(const std::vector<double>&)> evaluateOne = [&](const std::vector<double>& z) {
        const std::vector<double> x = model.toPhysical(z);
        HistoryRow row;
        if (auto found = history.find(x)) {
            row = *found;
            ++fit.reused;
        } else {
            row.stream = 0;
            row.step = step;
            row.physical = x;
            row.evaluation = evaluateCandidate(model, data, x, options.stepBudget);
            history.append(row);
            ++fit.simulated;
        }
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
            msg << label << " #" << step << ": fit rms " << number(std::sqrt(e.objective)) << " m/s^2"
                << (e.ok ? "" : " (failed: " + e.failure + ")") << ", best " << number(std::sqrt(best.evaluation.objective));
            options.progress(msg.str());
        }
        PointValue v;
        v.objective = e.objective;
        return v;
    };

    OptimizerProblem problem;
    const std::vector<double> x0 = model.initialPhysical();
    for (const auto& p : model.parameters()) {
        if (p.logScale) {
            problem.lower.push_back(std::log(p.lower / p.initial));
            problem.upper.push_back(std::log(p.upper / p.initial));
        } else {
            problem.lower.push_back((p.lower - p.initial) / ((p.upper - p.lower) / 4.0));
            problem.upper.push_back((p.upper - p.initial) / ((p.upper - p.lower) / 4.0));
        }
    }
    problem.start = screenExtension(model, problem.lower, problem.upper, evaluateOne);
    problem.constraintCount = 0;
    problem.jobs = 1;
    problem.evaluate = [&](int, const std::vector<std::vector<double>>& points) {
        std::vector<PointValue> out;
        for (const auto& z : points) out.push_back(evaluateOne(z));
        return out;
    };
    if (x0.empty()) {
        evaluateOne({});
        fit.status = "no parameters";
    } else {
        OptimizerSettings settings;
        settings.maxEvaluations = options.maxEvaluations;
        settings.initialStep = options.initialStep;
        settings.xTolerance = options.xTolerance;
        const OptimizerOutcome outcome = makeOptimizer("cobyla")->minimize(problem, settings);
        fit.status = outcome.status;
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

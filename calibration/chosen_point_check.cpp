#include "calibration/chosen_point_check.h"

#include "common/errors.h"
#include "common/parallel_for.h"

#include <cmath>
#include <functional>

namespace forkbench {

PointSimulation simulatePoint(const CalibrationProblem& problem, const std::vector<double>& physical, bool whole) {
    PointSimulation p;
    try {
        const SimulationOutcome o = problem.simulate(physical, whole);
        p.targets = problem.targetsOf(o);
        p.residuals = problem.signalResiduals(o.run.channels);
        p.steps = o.run.steps;
        if (whole) {
            p.channels = o.run.channels;
            p.features = recordFeaturesOf(o);
        }
        p.ok = true;
    } catch (const ComputationError& e) {
        p.failure = e.what();
    }
    return p;
}

long ChosenPointRuns::integratorSteps() const {
    long steps = whole.steps + base.steps;
    for (const auto& r : moved) steps += r.steps;
    return steps;
}

ChosenPointRuns simulateAroundChosenPoint(const CalibrationProblem& problem, const std::vector<double>& chosen,
                                          double h, int jobs) {
    const ParameterMap& map = problem.map();
    const std::size_t n = map.size();
    const std::vector<double> zChosen = map.toOptimiser(chosen);
    const std::vector<double> upperZ = map.upperZ();
    ChosenPointRuns runs;
    runs.steps.resize(n);
    runs.moved.resize(n);
    // Task 0 the whole record, 1 the short one, 2 + j parameter j moved.
    std::vector<std::function<PointSimulation()>> tasks;
    tasks.push_back([&] { return simulatePoint(problem, chosen, true); });
    tasks.push_back([&] { return simulatePoint(problem, chosen, false); });
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<double> z = zChosen;
        runs.steps[j] = z[j] + h <= upperZ[j] ? h : -h;
        z[j] += runs.steps[j];
        const std::vector<double> x = map.toPhysical(z);
        tasks.push_back([&problem, x] { return simulatePoint(problem, x, false); });
    }
    parallelFor(tasks.size(), jobs, [&](std::size_t i) {
        PointSimulation& result = i == 0 ? runs.whole : i == 1 ? runs.base : runs.moved[i - 2];
        result = tasks[i]();
    });
    return runs;
}

ChosenPointIdentifiability analyseChosenPoint(const ChosenPointRuns& runs, const ParameterMap& map,
                                              const CalibrationSpec& spec) {
    const std::size_t n = map.size();
    ChosenPointIdentifiability id;
    id.published.assign(3, std::vector<double>(n, 0.0));
    std::vector<std::vector<double>> signal;
    const PointSimulation& base = runs.base;
    if (base.ok) {
        signal.assign(base.residuals.size(), std::vector<double>(n, 0.0));
        for (std::size_t j = 0; j < n; ++j) {
            const PointSimulation& r = runs.moved[j];
            if (!r.ok) {
                id.warnings.push_back("identifiability: the run with " + map.names()[j] + " changed failed: " +
                                      r.failure);
                continue;
            }
            const double t0[3] = {base.targets.pk1_mps2, base.targets.pk2_mps2, base.targets.pitch_hz};
            const double t1[3] = {r.targets.pk1_mps2, r.targets.pk2_mps2, r.targets.pitch_hz};
            for (int i = 0; i < 3; ++i) id.published[i][j] = (t1[i] - t0[i]) / std::fabs(t0[i]) / runs.steps[j];
            for (std::size_t k = 0; k < base.residuals.size(); ++k)
                signal[k][j] = (r.residuals[k] - base.residuals[k]) / runs.steps[j];
        }
    } else {
        id.warnings.push_back("identifiability: the short-record run at the chosen point failed: " + base.failure);
    }
    id.publishedReport = analyseIdentifiability(id.published, {"pk1", "pk2", "pitch_hz"}, map.names(),
                                                spec.identifiability);
    if (!signal.empty())
        id.signalReport = analyseIdentifiability(signal,
                                                 {std::to_string(signal.size()) + " normalised residual samples of " +
                                                  std::to_string(spec.signal.channels.size()) + " channels"},
                                                 map.names(), spec.identifiability);
    return id;
}

}  // namespace forkbench

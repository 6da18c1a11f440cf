/// isres: the improved stochastic ranking evolution strategy of Runarsson and Yao, "Search
/// biases in constrained evolutionary optimization", IEEE Trans. SMC-C 35(2), 2005, written
/// here so that each generation's population is one parallel batch. Parameters from the
/// paper: survivors mu = lambda / 7, ranking probability P_f = 0.45, differential step
/// gamma = 0.85, step smoothing alpha = 0.2, expected convergence rate phi = 1.
#include "calibration/optimizer_support.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace forkbench {

namespace {

double penaltyOf(const PointValue& v) {
    double p = 0;
    for (double c : v.constraints) {
        const double g = std::isnan(c) ? 1e150 : std::max(c, 0.0);
        p += g * g;
    }
    return std::isfinite(v.objective) ? p : std::max(p, 1e300);
}

/// Stochastic ranking (Runarsson and Yao 2000): a bubble sort that compares two adjacent
/// individuals by objective when both are feasible or with probability P_f, else by penalty.
std::vector<std::size_t> rankStochastically(const std::vector<PointValue>& v, RandomStream& rng) {
    const double pf = 0.45;
    std::vector<double> penalty(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) penalty[k] = penaltyOf(v[k]);
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t sweep = 0; sweep < v.size(); ++sweep) {
        bool swapped = false;
        for (std::size_t j = 0; j + 1 < v.size(); ++j) {
            const std::size_t a = order[j], b = order[j + 1];
            const double u = rng.uniform();
            const bool byObjective = (penalty[a] == 0 && penalty[b] == 0) || u < pf;
            const bool swap = byObjective ? v[a].objective > v[b].objective : penalty[a] > penalty[b];
            if (swap) {
                std::swap(order[j], order[j + 1]);
                swapped = true;
            }
        }
        if (!swapped) break;
    }
    return order;
}

class IsresOptimizer : public Optimizer {
public:
    std::string name() const override { return "isres"; }
    OptimizerOutcome minimize(const OptimizerProblem& p, const OptimizerSettings& s) const override {
        const std::size_t n = p.start.size();
        const std::size_t lambda =
            s.population > 0 ? s.population : kCalibrationSettings.isresPopulationPerUnknown * (n + 1);
        const std::size_t mu = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(lambda / 7.0)));
        const double gamma = 0.85, alpha = 0.2, phi = 1.0;
        const double tauGlobal = phi / std::sqrt(2.0 * n), tauLocal = phi / std::sqrt(2.0 * std::sqrt(double(n)));
        RandomStream rng(s.seed);
        TrackedEvaluator tracker(p, 0, s.maxEvaluations, s.stopValue);

        std::vector<double> sigmaMax(n);
        for (std::size_t j = 0; j < n; ++j) sigmaMax[j] = (p.upper[j] - p.lower[j]) / std::sqrt(double(n));
        std::vector<std::vector<double>> x(lambda, std::vector<double>(n)), sigma(lambda, sigmaMax);
        x[0] = clampToBox(p.start, p.lower, p.upper);
        for (std::size_t k = 1; k < lambda; ++k)
            for (std::size_t j = 0; j < n; ++j) x[k][j] = rng.uniform(p.lower[j], p.upper[j]);

        std::string status = "maximum evaluations reached";
        bool converged = false;
        for (;;) {
            const std::size_t count = std::min<std::size_t>(lambda, std::max(tracker.remaining(), 0));
            if (count == 0) break;
            x.resize(count);
            sigma.resize(count);
            const std::vector<PointValue> v = tracker.evaluate(x);
            if (tracker.stopValueReached()) {
                status = "stop value reached at a feasible point";
                converged = true;
                break;
            }
            if (count < lambda) break;  // the budget ended inside this generation
            const std::vector<std::size_t> order = rankStochastically(v, rng);
            std::vector<std::vector<double>> px(mu), ps(mu);
            for (std::size_t i = 0; i < mu; ++i) {
                px[i] = x[order[i]];
                ps[i] = sigma[order[i]];
            }
            double largestSigma = 0;
            for (const auto& si : ps)
                for (double sj : si) largestSigma = std::max(largestSigma, sj);
            if (largestSigma < s.xTolerance) {
                status = "step sizes below the x tolerance";
                converged = true;
                break;
            }
            std::vector<std::vector<double>> nx(lambda), ns(lambda);
            for (std::size_t k = 0; k < lambda; ++k) {
                const std::size_t i = k % mu;
                if (k + 1 < mu) {  // differential variation of the best survivors
                    std::vector<double> c(n);
                    bool inside = true;
                    for (std::size_t j = 0; j < n; ++j) {
                        c[j] = px[k][j] + gamma * (px[0][j] - px[k + 1][j]);
                        inside = inside && c[j] >= p.lower[j] && c[j] <= p.upper[j];
                    }
                    if (inside) {
                        nx[k] = c;
                        ns[k] = ps[k];
                        continue;
                    }
                }
                // Self-adaptive lognormal mutation with exponential smoothing of the step.
                const double global = tauGlobal * rng.normal();
                nx[k].resize(n);
                ns[k].resize(n);
                for (std::size_t j = 0; j < n; ++j) {
                    const double sj = std::min(ps[i][j] * std::exp(global + tauLocal * rng.normal()), sigmaMax[j]);
                    double c = px[i][j] + sj * rng.normal();
                    for (int tries = 0; (c < p.lower[j] || c > p.upper[j]) && tries < 10; ++tries)
                        c = px[i][j] + sj * rng.normal();
                    nx[k][j] = std::min(std::max(c, p.lower[j]), p.upper[j]);
                    ns[k][j] = ps[i][j] + alpha * (sj - ps[i][j]);
                }
            }
            x = std::move(nx);
            sigma = std::move(ns);
        }
        return tracker.outcome(tracker.best(), status, converged);
    }
};

}  // namespace

std::unique_ptr<Optimizer> makeIsresOptimizer() { return std::make_unique<IsresOptimizer>(); }

}  // namespace forkbench

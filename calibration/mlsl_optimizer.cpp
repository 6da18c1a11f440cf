/// mlsl: multi-level single linkage (Rinnooy Kan and Timmer, "Stochastic global optimization
/// methods part II: multi level methods", Math. Programming 39, 1987). A low-discrepancy
/// sample of the box (Halton, shifted by the seed) is one parallel batch; in the unit cube a
/// sample point starts a local search when no better-ranked sample point lies within the
/// critical distance r = pi^(-1/2) (Gamma(1 + n/2) sigma ln N / N)^(1/n), sigma = 4. Up to
/// `multistartStarts` COBYLA searches run in parallel threads, each on its own stream with
/// an equal share of the remaining budget, so the result does not depend on --jobs.
#include "calibration/optimizer_support.h"
#include "common/parallel_for.h"

#include <cmath>
#include <numeric>

namespace forkbench {

namespace {

double halton(std::size_t index, unsigned base) {
    double f = 1, r = 0;
    for (std::size_t i = index; i > 0; i /= base) {
        f /= base;
        r += f * static_cast<double>(i % base);
    }
    return r;
}

unsigned prime(std::size_t k) {
    unsigned candidate = 2;
    for (std::size_t found = 0;; ++candidate) {
        bool isPrime = true;
        for (unsigned d = 2; d * d <= candidate; ++d)
            if (candidate % d == 0) isPrime = false;
        if (isPrime && found++ == k) return candidate;
    }
}

class MlslOptimizer : public Optimizer {
public:
    std::string name() const override { return "mlsl"; }
    OptimizerOutcome minimize(const OptimizerProblem& p, const OptimizerSettings& s) const override {
        const std::size_t n = p.start.size();
        const int wanted = s.multistartSamples > 0
                               ? s.multistartSamples
                               : static_cast<int>(kCalibrationSettings.multistartSamplesPerUnknown * (n + 1));
        const int samples = std::max(1, std::min(wanted, s.maxEvaluations / 2));
        RandomStream rng(s.seed);
        std::vector<double> shift(n);
        for (double& v : shift) v = rng.uniform();
        std::vector<std::vector<double>> unit(samples, std::vector<double>(n)), x(samples, std::vector<double>(n));
        x[0] = clampToBox(p.start, p.lower, p.upper);
        for (std::size_t j = 0; j < n; ++j)
            unit[0][j] = p.upper[j] > p.lower[j] ? (x[0][j] - p.lower[j]) / (p.upper[j] - p.lower[j]) : 0.5;
        for (int k = 1; k < samples; ++k)
            for (std::size_t j = 0; j < n; ++j) {
                unit[k][j] = std::fmod(halton(k, prime(j)) + shift[j], 1.0);
                x[k][j] = p.lower[j] + unit[k][j] * (p.upper[j] - p.lower[j]);
            }
        TrackedEvaluator sampler(p, 0, samples, s.stopValue);
        const std::vector<PointValue> v = sampler.evaluate(x);

        std::vector<std::size_t> order(samples);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return isBetter(v[a], v[b]); });
        const double N = samples, sigma = 4.0;
        const double r = std::pow(std::tgamma(1.0 + n / 2.0) * sigma * std::log(N) / N, 1.0 / n) / std::sqrt(M_PI);
        std::vector<std::size_t> starts;
        for (std::size_t a = 0; a < order.size() && static_cast<int>(starts.size()) < s.multistartStarts; ++a) {
            bool nearBetter = false;
            for (std::size_t b = 0; b < a && !nearBetter; ++b) {
                double d2 = 0;
                for (std::size_t j = 0; j < n; ++j) d2 += std::pow(unit[order[a]][j] - unit[order[b]][j], 2);
                nearBetter = std::sqrt(d2) < r;
            }
            if (!nearBetter) starts.push_back(order[a]);
        }
        if (sampler.stopValueReached() || starts.empty())
            return sampler.outcome(sampler.best(), "stop value reached in the sample", sampler.stopValueReached());

        const int budget = (s.maxEvaluations - sampler.evaluations()) / static_cast<int>(starts.size());
        std::vector<OptimizerOutcome> local(starts.size());
        parallelFor(starts.size(), p.jobs, [&](std::size_t i) {
            local[i] = runCobyla(p, s, static_cast<int>(i) + 1, budget, x[starts[i]],
                                 kCalibrationSettings.multistartStepFactor * s.initialStep);
        });

        OptimizerOutcome out = sampler.outcome(sampler.best(), "", false);
        int converged = 0;
        for (const OptimizerOutcome& o : local) {
            out.evaluations += o.evaluations;
            converged += o.converged ? 1 : 0;
            if (isBetter(o.bestValue, out.bestValue)) {
                out.best = o.best;
                out.bestValue = o.bestValue;
                out.bestStream = o.bestStream;
                out.bestStep = o.bestStep;
            }
        }
        out.returned = out.best;
        out.converged = converged > 0;
        out.status = std::to_string(samples) + " sample points, " + std::to_string(starts.size()) +
                     " local COBYLA searches (" + std::to_string(converged) + " converged)";
        return out;
    }
};

}  // namespace

std::unique_ptr<Optimizer> makeMlslOptimizer() { return std::make_unique<MlslOptimizer>(); }

}  // namespace forkbench

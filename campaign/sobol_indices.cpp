#include "campaign/sobol_indices.h"

#include "campaign/design_of_experiments.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace forkbench {

namespace {

/// One base sample's runs: f(A_j), f(B_j), f(A_B^i_j) for i = 1..p.
struct Block {
    double a = 0, b = 0;
    std::vector<double> ab;
};

struct Estimate {
    std::vector<double> first, total;
    double variance = 0;
};

Estimate estimate(const std::vector<const Block*>& blocks, std::size_t p) {
    const double n = static_cast<double>(blocks.size());
    double mean = 0;
    for (const Block* k : blocks) mean += (k->a + k->b) / (2 * n);
    double variance = 0;
    for (const Block* k : blocks) variance += ((k->a - mean) * (k->a - mean) + (k->b - mean) * (k->b - mean)) / (2 * n - 1);
    Estimate e;
    e.variance = variance;
    for (std::size_t i = 0; i < p; ++i) {
        double s = 0, st = 0;
        for (const Block* k : blocks) {
            s += (k->b - mean) * (k->ab[i] - k->a);
            st += (k->a - k->ab[i]) * (k->a - k->ab[i]);
        }
        e.first.push_back(variance > 0 ? s / n / variance : NAN);
        e.total.push_back(variance > 0 ? st / (2 * n) / variance : NAN);
    }
    return e;
}

/// The q-quantile of sorted values (linear interpolation between order statistics).
double quantile(const std::vector<double>& sorted, double q) {
    const double at = q * static_cast<double>(sorted.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
    return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::vector<std::vector<double>> saltelliDesign(int parameters, int baseSamples) {
    if (parameters < 1 || baseSamples < 2)
        throw InputError("Saltelli design: " + std::to_string(parameters) + " parameters and " +
                         std::to_string(baseSamples) + " base samples (at least 1 and 2)");
    const std::size_t p = static_cast<std::size_t>(parameters);
    // The sequence's first point (after the origin) is (0.5, ..., 0.5): its A and B are the
    // same point, a block that carries no information; it is skipped.
    const std::vector<std::vector<double>> sobol = sobolDesign(2 * parameters, baseSamples + 1);
    std::vector<std::vector<double>> out;
    out.reserve(static_cast<std::size_t>(baseSamples) * (p + 2));
    for (auto it = sobol.begin() + 1; it != sobol.end(); ++it) {
        const std::vector<double>& x = *it;
        const std::vector<double> a(x.begin(), x.begin() + static_cast<long>(p));
        const std::vector<double> b(x.begin() + static_cast<long>(p), x.end());
        out.push_back(a);
        out.push_back(b);
        for (std::size_t i = 0; i < p; ++i) {
            std::vector<double> ab = a;
            ab[i] = b[i];
            out.push_back(std::move(ab));
        }
    }
    return out;
}

SobolIndices estimateSobolIndices(const std::vector<double>& values, int parameters, int bootstrapResamples,
                                  std::uint64_t seed) {
    const std::size_t p = static_cast<std::size_t>(std::max(parameters, 1));
    if (values.size() % (p + 2) != 0)
        throw InputError("Sobol indices: " + std::to_string(values.size()) + " values are not whole blocks of p + 2 = " +
                         std::to_string(p + 2));
    std::vector<Block> blocks;
    for (std::size_t j = 0; j < values.size(); j += p + 2) {
        Block k{values[j], values[j + 1], std::vector<double>(values.begin() + static_cast<long>(j + 2),
                                                              values.begin() + static_cast<long>(j + p + 2))};
        bool complete = std::isfinite(k.a) && std::isfinite(k.b);
        for (double x : k.ab) complete = complete && std::isfinite(x);
        if (complete) blocks.push_back(std::move(k));
    }
    if (blocks.size() < 2)
        throw InputError("Sobol indices: " + std::to_string(blocks.size()) + " complete base samples of " +
                         std::to_string(values.size() / (p + 2)) + ", at least 2 needed");
    std::vector<const Block*> all;
    for (const Block& k : blocks) all.push_back(&k);
    const Estimate point = estimate(all, p);
    if (!(point.variance > 0)) throw InputError("Sobol indices: the output does not vary over the design (variance 0)");

    std::mt19937_64 engine(seed);
    std::vector<std::vector<double>> firstDraws(p), totalDraws(p);
    std::vector<const Block*> resample(all.size());
    for (int r = 0; r < bootstrapResamples; ++r) {
        // engine() % n: the standard fixes mt19937_64's output, not uniform_int_distribution's
        // algorithm, so the intervals are the same on every library; the modulo bias is below
        // n / 2^64.
        for (const Block*& k : resample) k = all[engine() % all.size()];
        const Estimate e = estimate(resample, p);
        if (!(e.variance > 0)) continue;
        for (std::size_t i = 0; i < p; ++i) {
            firstDraws[i].push_back(e.first[i]);
            totalDraws[i].push_back(e.total[i]);
        }
    }
    SobolIndices out;
    out.variance = point.variance;
    out.baseSamplesUsed = static_cast<int>(blocks.size());
    for (std::size_t i = 0; i < p; ++i) {
        auto index = [&](double value, std::vector<double>& draws) {
            SobolIndex s{value, value, value};
            if (!draws.empty()) {
                std::sort(draws.begin(), draws.end());
                s.lower = quantile(draws, 0.025);
                s.upper = quantile(draws, 0.975);
            }
            return s;
        };
        out.first.push_back(index(point.first[i], firstDraws[i]));
        out.total.push_back(index(point.total[i], totalDraws[i]));
    }
    return out;
}

}  // namespace forkbench

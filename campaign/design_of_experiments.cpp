#include "campaign/design_of_experiments.h"

#include <boost/random/sobol.hpp>

#include <numeric>
#include <random>
#include <stdexcept>

namespace forkbench {

namespace {

/// A double in [0, 1) from the 53 high bits of a 64-bit word.
double unitInterval(std::uint64_t word) { return static_cast<double>(word >> 11) * 0x1.0p-53; }

/// Uniform in [0, bound) without modulo bias (rejection of the incomplete last block).
std::uint64_t uniformBelow(std::mt19937_64& engine, std::uint64_t bound) {
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
    for (;;) {
        const std::uint64_t word = engine();
        if (word < limit) return word % bound;
    }
}

void checkSize(int dimensions, int points, const char* what) {
    if (dimensions < 1 || points < 1) throw std::invalid_argument(std::string(what) + ": needs at least one dimension and one point");
}

}  // namespace

std::vector<std::vector<double>> fullGridDesign(int dimensions, int levels) {
    checkSize(dimensions, levels, "fullGridDesign");
    std::size_t count = 1;
    for (int d = 0; d < dimensions; ++d) count *= static_cast<std::size_t>(levels);
    std::vector<std::vector<double>> points(count, std::vector<double>(static_cast<std::size_t>(dimensions)));
    for (std::size_t i = 0; i < count; ++i) {
        std::size_t rest = i;
        for (int d = dimensions - 1; d >= 0; --d) {
            const std::size_t level = rest % static_cast<std::size_t>(levels);
            rest /= static_cast<std::size_t>(levels);
            points[i][static_cast<std::size_t>(d)] = levels == 1 ? 0.5 : static_cast<double>(level) / (levels - 1);
        }
    }
    return points;
}

std::vector<std::vector<double>> latinHypercubeDesign(int dimensions, int points, std::uint64_t seed) {
    checkSize(dimensions, points, "latinHypercubeDesign");
    std::mt19937_64 engine(seed);
    const std::size_t n = static_cast<std::size_t>(points);
    std::vector<std::vector<double>> out(n, std::vector<double>(static_cast<std::size_t>(dimensions)));
    for (int d = 0; d < dimensions; ++d) {
        std::vector<std::size_t> stratum(n);
        std::iota(stratum.begin(), stratum.end(), std::size_t{0});
        for (std::size_t k = n - 1; k > 0; --k) std::swap(stratum[k], stratum[uniformBelow(engine, k + 1)]);  // Fisher-Yates
        for (std::size_t i = 0; i < n; ++i)
            out[i][static_cast<std::size_t>(d)] = (static_cast<double>(stratum[i]) + unitInterval(engine())) / static_cast<double>(n);
    }
    return out;
}

std::vector<std::vector<double>> sobolDesign(int dimensions, int points) {
    checkSize(dimensions, points, "sobolDesign");
    boost::random::sobol engine(static_cast<std::size_t>(dimensions));
    std::vector<std::vector<double>> out(static_cast<std::size_t>(points), std::vector<double>(static_cast<std::size_t>(dimensions)));
    for (auto& point : out)
        for (double& x : point) x = unitInterval(engine());
    return out;
}

}  // namespace forkbench

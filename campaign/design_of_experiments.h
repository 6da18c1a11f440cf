#pragma once
/// Designs of experiments over a box: points in the unit cube [0, 1)^d, scaled to the
/// parameters' bounds by the caller. All three are deterministic: the same arguments give
/// the same points on every machine (no std:: distribution, whose algorithms the standard
/// leaves to the library).
#include <cstdint>
#include <vector>

namespace forkbench {

/// Every combination of `levels` equally spaced values per dimension, 0 and 1 included
/// (0.5 for one level); the last dimension varies fastest. levels^d points.
std::vector<std::vector<double>> fullGridDesign(int dimensions, int levels);

/// A Latin hypercube of n points (McKay, Beckman and Conover 1979): each dimension's n
/// strata [k/n, (k+1)/n) hold one point each, placed uniformly inside its stratum; the
/// strata are paired across dimensions by independent random permutations. Random numbers
/// from std::mt19937_64 (whose output sequence the standard fixes) seeded with `seed`.
std::vector<std::vector<double>> latinHypercubeDesign(int dimensions, int points, std::uint64_t seed);

/// The first n points of the Sobol sequence (Boost.Random's sobol engine, Joe and Kuo's
/// direction numbers), without the origin: (0.5, 0.5, ...), (0.75, 0.25, ...), ...
std::vector<std::vector<double>> sobolDesign(int dimensions, int points);

}  // namespace forkbench

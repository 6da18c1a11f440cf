#pragma once
/// Variance-based sensitivity: Sobol first-order and total indices from Saltelli's sampling
/// scheme, with bootstrap confidence intervals.
///
/// Design (Saltelli 2002; Saltelli et al. 2010, "Variance based sensitivity analysis of model
/// output", Comput. Phys. Commun. 181): two independent matrices A and B of N points each in
/// the unit cube, here the first p and the last p coordinates of a 2p-dimensional Sobol
/// sequence (quasi-random, so the estimates converge faster than with random points; its
/// first point, where A and B coincide, skipped), and
/// for each parameter i the matrix A_B^i, A with its column i taken from B. The model runs
/// on N (p + 2) points, ordered per base sample j: A_j, B_j, A_B^1_j, ..., A_B^p_j.
///
/// Estimators (Saltelli et al. 2010, Table 2, rows b and f), V the variance of f over the
/// 2N points of A and B:
///   first order  S_i  = (1/N) sum_j (f(B)_j - m) (f(A_B^i)_j - f(A)_j) / V   (Saltelli 2010)
/// with m the mean of f over A and B: subtracting a constant leaves the estimator's
/// expectation as it is (the differences average to zero) but removes the noise that a large
/// mean (pk1 about 30 m/s^2 against a spread of a few) multiplies into it; without it, 16
/// base samples gave first-order indices of -2.5 and +4.3 where indices lie in [0, 1].
///   total        ST_i = (1/2N) sum_j (f(A)_j - f(A_B^i)_j)^2 / V         (Jansen 1999)
/// The 95 % intervals are bootstrap percentiles: the base samples j resampled with
/// replacement (each resample keeps a sample's p + 2 runs together), the indices estimated
/// again, the 2.5 and 97.5 % quantiles taken. A base sample with any failed run (NaN) is
/// left out whole, so the estimators see only complete blocks.
#include <cstdint>
#include <vector>

namespace forkbench {

/// The N (p + 2) points in the order above.
std::vector<std::vector<double>> saltelliDesign(int parameters, int baseSamples);

struct SobolIndex {
    double value = 0;
    double lower = 0, upper = 0;  ///< 95 % bootstrap interval
};

struct SobolIndices {
    std::vector<SobolIndex> first, total;  ///< per parameter
    double variance = 0;                   ///< V of the complete blocks
    int baseSamplesUsed = 0;               ///< complete blocks
};

/// @param values  f on saltelliDesign(parameters, N), in its order (N (p + 2) values)
/// @throws InputError when the count does not match, fewer than two blocks are complete, or
/// the output does not vary (V = 0: no index is defined).
SobolIndices estimateSobolIndices(const std::vector<double>& values, int parameters, int bootstrapResamples,
                                  std::uint64_t seed);

}  // namespace forkbench

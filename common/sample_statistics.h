#pragma once
/// Mean and sample standard deviation of a set of values, the non-finite ones left out (a
/// run whose feature could not be found is NaN, not a number to average).
#include <cmath>
#include <utility>
#include <vector>

namespace forkbench {

/// {mean, sample standard deviation}; the deviation is 0 with fewer than two finite values,
/// the mean 0 with none.
inline std::pair<double, double> meanAndStdDev(const std::vector<double>& v) {
    double sum = 0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) sum += x, ++n;
    if (n < 2) return {n ? sum : 0.0, 0.0};
    const double mean = sum / n;
    double ss = 0;
    for (double x : v)
        if (std::isfinite(x)) ss += (x - mean) * (x - mean);
    return {mean, std::sqrt(ss / (n - 1))};
}

}  // namespace forkbench

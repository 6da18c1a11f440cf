#include "loads/level_crossings.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace forkbench {

std::vector<double> makeLevelGrid(double lowest, double highest, std::size_t count) {
    if (count == 0) throw InputError("level crossings need at least one level, got 0");
    if (!std::isfinite(lowest) || !std::isfinite(highest) || highest < lowest)
        throw InputError("level range must be finite and ascending, got [" + formatNumber(lowest) +
                         ", " + formatNumber(highest) + "]");
    if (highest == lowest) return {lowest};
    std::vector<double> levels(count);
    const double width = (highest - lowest) / static_cast<double>(count);
    for (std::size_t k = 0; k < count; ++k) levels[k] = lowest + (static_cast<double>(k) + 0.5) * width;
    return levels;
}

LevelCrossingCounter::LevelCrossingCounter(std::vector<double> levels)
    : levels_(std::move(levels)), difference_(levels_.size() + 1, 0) {
    if (levels_.empty()) throw InputError("level crossings need at least one level, got none");
    for (std::size_t k = 0; k < levels_.size(); ++k) {
        if (!std::isfinite(levels_[k]))
            throw InputError("level " + std::to_string(k) + " is not finite (" + formatNumber(levels_[k]) + ")");
        if (k > 0 && !(levels_[k] > levels_[k - 1]))
            throw InputError("levels must be strictly ascending: level " + std::to_string(k) + " (" +
                             formatNumber(levels_[k]) + ") follows " + formatNumber(levels_[k - 1]));
    }
    if (levels_.size() > 1) {
        const double step = (levels_.back() - levels_.front()) / static_cast<double>(levels_.size() - 1);
        uniform_ = true;
        for (std::size_t k = 0; k < levels_.size() && uniform_; ++k)
            uniform_ = std::abs(levels_[k] - (levels_.front() + static_cast<double>(k) * step)) <= 1e-9 * step;
        inverseStep_ = 1.0 / step;
    }
}

std::size_t LevelCrossingCounter::findFirstAbove(double x) const {
    const std::size_t n = levels_.size();
    if (!uniform_) return static_cast<std::size_t>(std::upper_bound(levels_.begin(), levels_.end(), x) - levels_.begin());
    // Estimate on the uniform grid, then settle against the levels themselves.
    const double position = (x - levels_[0]) * inverseStep_ + 1.0;
    std::size_t k = position <= 0 ? 0 : std::min(static_cast<std::size_t>(position), n);
    while (k > 0 && levels_[k - 1] > x) --k;
    while (k < n && levels_[k] <= x) ++k;
    return k;
}

void LevelCrossingCounter::feed(double value) {
    if (started_ && value > previous_) {
        // Levels L with previous < L <= value: [first above previous, first above value).
        const std::size_t first = findFirstAbove(previous_);
        const std::size_t last = findFirstAbove(value);
        if (first != last) {
            ++difference_[first];
            --difference_[last];
        }
    }
    started_ = true;
    previous_ = value;
}

void LevelCrossingCounter::feed(const double* values, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) feed(values[k]);
}

std::vector<std::uint64_t> LevelCrossingCounter::calcUpCrossings() const {
    std::vector<std::uint64_t> counts(levels_.size());
    std::int64_t running = 0;
    for (std::size_t k = 0; k < levels_.size(); ++k) {
        running += difference_[k];
        counts[k] = static_cast<std::uint64_t>(running);
    }
    return counts;
}

}  // namespace forkbench

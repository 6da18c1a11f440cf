#include "loads/reversals.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace forkbench {

ReversalFilter::ReversalFilter(double hysteresis, ReversalSink sink)
    : hysteresis_(hysteresis), sink_(std::move(sink)) {
    if (!std::isfinite(hysteresis) || hysteresis < 0)
        throw InputError("hysteresis must be a finite number >= 0, got " + formatNumber(hysteresis));
}

inline void ReversalFilter::emit(double value, std::size_t index, bool isPeak) {
    if (sink_) sink_(Reversal{value, index, isPeak});
}

void ReversalFilter::rejectSample(double x) const {
    throw InputError("sample " + std::to_string(next_) + " is not finite (" + formatNumber(x) + ")");
}

void ReversalFilter::stepInitialBand(double x) {
    if (!std::isfinite(x)) rejectSample(x);
    const std::size_t i = next_++;
    if (i == 0) {
        high_ = low_ = x;
        highIndex_ = lowIndex_ = 0;
        return;
    }
    bool rose = false;
    if (x > high_) {
        high_ = x;
        highIndex_ = i;
        rose = true;
    } else if (x < low_) {
        low_ = x;
        lowIndex_ = i;
    } else {
        return;
    }
    if (high_ - low_ <= hysteresis_) return;
    // First departure by more than h: the band's opposite extreme starts the record.
    if (rose) {
        emit(low_, lowIndex_, false);
        direction_ = 1;
        candidate_ = high_;
        candidateIndex_ = highIndex_;
    } else {
        emit(high_, highIndex_, true);
        direction_ = -1;
        candidate_ = low_;
        candidateIndex_ = lowIndex_;
    }
}

void ReversalFilter::feed(double value) { feed(&value, 1); }

void ReversalFilter::feed(const double* values, std::size_t count) {
    std::size_t k = 0;
    while (k < count && direction_ == 0) stepInitialBand(values[k++]);
    // The state lives in locals here: the sink is opaque to the optimiser, members would be
    // reloaded on every sample.
    const double h = hysteresis_;
    const double largest = std::numeric_limits<double>::max();
    int direction = direction_;
    double candidate = candidate_;
    std::size_t candidateIndex = candidateIndex_;
    std::size_t i = next_;
    for (; k < count; ++k, ++i) {
        const double x = values[k];
        if (!(std::abs(x) <= largest)) break;
        if (direction > 0) {
            if (x > candidate) {
                candidate = x;
                candidateIndex = i;
            } else if (candidate - x > h) {
                next_ = i + 1;
                emit(candidate, candidateIndex, true);
                direction = -1;
                candidate = x;
                candidateIndex = i;
            }
        } else {
            if (x < candidate) {
                candidate = x;
                candidateIndex = i;
            } else if (x - candidate > h) {
                next_ = i + 1;
                emit(candidate, candidateIndex, false);
                direction = 1;
                candidate = x;
                candidateIndex = i;
            }
        }
    }
    next_ = i;
    direction_ = direction;
    candidate_ = candidate;
    candidateIndex_ = candidateIndex;
    if (k < count) rejectSample(values[k]);
}

void ReversalFilter::finalize() {
    if (direction_ != 0) emit(candidate_, candidateIndex_, direction_ > 0);
    next_ = 0;
    direction_ = 0;
}

std::vector<Reversal> findReversals(const std::vector<double>& values, double hysteresis) {
    std::vector<Reversal> out;
    ReversalFilter filter(hysteresis, [&out](const Reversal& r) { out.push_back(r); });
    filter.feed(values);
    filter.finalize();
    return out;
}

}  // namespace forkbench

#include "measurement/run_alignment.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

namespace {

/// Catmull-Rom interpolation of v at fractional sample index x, ends held.
double sampleAt(const std::vector<double>& v, double x) {
    const long n = static_cast<long>(v.size());
    auto at = [&](long i) { return v[static_cast<std::size_t>(std::clamp<long>(i, 0, n - 1))]; };
    const long i = static_cast<long>(std::floor(x));
    const double t = x - static_cast<double>(i);
    const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    return p1 + 0.5 * t * (p2 - p0 + t * (2 * p0 - 5 * p1 + 4 * p2 - p3 + t * (3 * (p1 - p2) + p3 - p0)));
}

/// The offset [samples] at which `run`, read later by it, best matches `reference` on the
/// samples [first, last): the peak of the cross-correlation summed over channels, refined
/// by a parabola through the peak and its neighbours.
double bestLag(const TimeHistory& reference, const TimeHistory& run, std::size_t first, std::size_t last, long maxLag) {
    const long n = static_cast<long>(run.sampleCount());
    std::vector<double> c(static_cast<std::size_t>(2 * maxLag + 1), 0.0);
    for (std::size_t ch = 0; ch < reference.channels.size(); ++ch) {
        const std::vector<double>& r = reference.channels[ch].values;
        const std::vector<double>& v = run.get(reference.channels[ch].name).values;
        for (long lag = -maxLag; lag <= maxLag; ++lag) {
            double sum = 0;
            for (std::size_t k = first; k < last; ++k) {
                const long j = std::clamp<long>(static_cast<long>(k) + lag, 0, n - 1);
                sum += r[k] * v[static_cast<std::size_t>(j)];
            }
            c[static_cast<std::size_t>(lag + maxLag)] += sum;
        }
    }
    const std::size_t peak = static_cast<std::size_t>(std::max_element(c.begin(), c.end()) - c.begin());
    double lag = static_cast<double>(peak) - static_cast<double>(maxLag);
    if (peak > 0 && peak + 1 < c.size()) {
        const double a = c[peak - 1], b = c[peak], d = c[peak + 1];
        const double curvature = a - 2 * b + d;
        if (curvature < 0) lag += 0.5 * (a - d) / curvature;
    }
    return lag;
}

std::size_t sampleIndex(const TimeHistory& h, double t) {
    const double step = h.sampleStep();
    const double k = std::round((t - h.time_s.front()) / step);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(h.sampleCount())));
}

}  // namespace

TimeHistory averageRuns(const std::vector<const TimeHistory*>& runs) {
    TimeHistory avg = *runs.front();
    for (std::size_t c = 0; c < avg.channels.size(); ++c) {
        std::vector<double>& v = avg.channels[c].values;
        for (std::size_t k = 0; k < v.size(); ++k) {
            double sum = 0;
            for (const TimeHistory* r : runs) sum += r->channels[c].values[k];
            v[k] = sum / static_cast<double>(runs.size());
        }
    }
    return avg;
}

TimeHistory shiftRun(const TimeHistory& run, const RunOffsets& offsets, double blendStart_s, double blendEnd_s) {
    TimeHistory out = run;
    const double step = run.sampleStep();
    for (std::size_t k = 0; k < run.sampleCount(); ++k) {
        const double t = run.time_s[k];
        const double w = std::clamp((t - blendStart_s) / (blendEnd_s - blendStart_s), 0.0, 1.0);
        const double x = static_cast<double>(k) + ((1 - w) * offsets.front_s + w * offsets.rear_s) / step;
        for (std::size_t c = 0; c < run.channels.size(); ++c) out.channels[c].values[k] = sampleAt(run.channels[c].values, x);
    }
    return out;
}

AlignedRuns alignRunsOnImpacts(const std::vector<TimeHistory>& runs, const FeatureWindows& windows,
                               const RunAlignmentOptions& o) {
    AlignedRuns out;
    out.runs = runs;
    out.offsets.assign(runs.size(), RunOffsets{});
    if (runs.size() < 2) return out;
    const TimeHistory& grid = runs.front();
    const double step = grid.sampleStep();
    const long maxLag = std::max(1L, std::lround(o.maxLag_s / step));
    // The blend ends before the rear window opens, so the rear offset holds on all of it.
    const double blendEnd_s = windows.rearImpact_s - o.windowBefore_s;
    const double blendStart_s = blendEnd_s - 0.06;
    const std::size_t frontFirst = sampleIndex(grid, windows.frontImpact_s - o.windowBefore_s);
    const std::size_t frontLast = sampleIndex(grid, std::min(windows.frontImpact_s + o.windowAfter_s, blendStart_s));
    const std::size_t rearFirst = sampleIndex(grid, windows.rearImpact_s - o.windowBefore_s);
    const std::size_t rearLast = sampleIndex(grid, windows.rearImpact_s + o.windowAfter_s);

    for (int pass = 0; pass < o.passes; ++pass) {
        std::vector<const TimeHistory*> current;
        for (const TimeHistory& r : out.runs) current.push_back(&r);
        const TimeHistory reference = averageRuns(current);
        RunOffsets mean;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            RunOffsets& off = out.offsets[r];
            if (frontLast > frontFirst) off.front_s = step * bestLag(reference, runs[r], frontFirst, frontLast, maxLag);
            if (rearLast > rearFirst) off.rear_s = step * bestLag(reference, runs[r], rearFirst, rearLast, maxLag);
            mean.front_s += off.front_s / static_cast<double>(runs.size());
            mean.rear_s += off.rear_s / static_cast<double>(runs.size());
        }
        for (std::size_t r = 0; r < runs.size(); ++r) {
            out.offsets[r].front_s -= mean.front_s;
            out.offsets[r].rear_s -= mean.rear_s;
            out.runs[r] = shiftRun(runs[r], out.offsets[r], blendStart_s, blendEnd_s);
        }
    }
    return out;
}

}  // namespace forkbench

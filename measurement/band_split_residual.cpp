#include "measurement/band_split_residual.h"
#include "common/errors.h"
#include "loads/butterworth.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

/// Centred moving average over 2 h + 1 samples (shorter at the ends).
std::vector<double> movingAverage(const std::vector<double>& x, std::size_t h) {
    std::vector<double> prefix(x.size() + 1, 0.0);
    for (std::size_t k = 0; k < x.size(); ++k) prefix[k + 1] = prefix[k] + x[k];
    std::vector<double> out(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
        const std::size_t a = k >= h ? k - h : 0, b = std::min(x.size(), k + h + 1);
        out[k] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
    }
    return out;
}

TimeHistory cut(const TimeHistory& h, std::size_t n) {
    if (n == 0 || n == h.sampleCount()) return h;
    if (h.sampleCount() < n) {
        std::ostringstream msg;
        msg << "band split: a record of " << h.sampleCount() << " samples, " << n << " needed";
        throw InputError(msg.str());
    }
    TimeHistory out;
    out.time_s.assign(h.time_s.begin(), h.time_s.begin() + static_cast<long>(n));
    for (const Channel& c : h.channels)
        out.channels.push_back({c.name, c.unit, std::vector<double>(c.values.begin(), c.values.begin() + static_cast<long>(n))});
    return out;
}

}  // namespace

BandSplitSettings rigBandSplit(double rigLowpass_hz, double frontImpact_s, std::size_t samples) {
    BandSplitSettings s;
    s.top_hz = rigLowpass_hz;
    constexpr double afterRecordStart_s = 0.05, beforeFrontImpact_s = 0.1;
    s.quietBegin_s = afterRecordStart_s;
    s.quietEnd_s = frontImpact_s - beforeFrontImpact_s;
    s.samples = samples;
    return s;
}

std::vector<double> highBandEdges(const BandSplitSettings& s) {
    std::vector<double> edges = {s.split_hz};
    while (2.0 * edges.back() <= 0.5 * s.top_hz) edges.push_back(2.0 * edges.back());
    return edges;
}

BandSplit splitBands(const std::vector<const TimeHistory*>& runs, const BandSplitSettings& s) {
    if (runs.empty()) throw InputError("band split: no records to split");
    std::vector<TimeHistory> records;
    for (const TimeHistory* r : runs) records.push_back(cut(*r, s.samples));
    const TimeHistory& first = records.front();
    const std::size_t n = first.sampleCount();
    const double fs = 1.0 / first.sampleStep();
    const std::size_t h = static_cast<std::size_t>(std::lround(0.5 * s.smoothing_s * fs));
    const std::vector<double> edges = highBandEdges(s);
    const double share = 1.0 / static_cast<double>(records.size());
    std::vector<std::size_t> quiet;  // the noise-floor segment's samples
    for (std::size_t k = 0; k < n; ++k)
        if (first.time_s[k] >= s.quietBegin_s && first.time_s[k] < s.quietEnd_s) quiet.push_back(k);
    BandSplit out;
    out.low = first;
    out.envelopes.assign(edges.size(), first);
    for (std::size_t c = 0; c < first.channels.size(); ++c) {
        // The filters are linear, so the low band of the average is the average of the runs'.
        std::vector<double> low(n, 0.0);
        std::vector<std::vector<double>> power(edges.size(), std::vector<double>(n, 0.0));
        for (const TimeHistory& r : records) {
            const std::vector<double>& x = r.channels[c].values;
            std::vector<std::vector<double>> below;  // x low-passed at each edge
            for (double edge : edges) below.push_back(lowpassZeroPhase(x, fs, edge, s.order));
            for (std::size_t k = 0; k < n; ++k) low[k] += share * below[0][k];
            for (std::size_t b = 0; b < edges.size(); ++b) {
                const std::vector<double>& upper = b + 1 < edges.size() ? below[b + 1] : x;
                std::vector<double> p(n);
                for (std::size_t k = 0; k < n; ++k) p[k] = (upper[k] - below[b][k]) * (upper[k] - below[b][k]);
                p = movingAverage(p, h);
                for (std::size_t k = 0; k < n; ++k) power[b][k] += share * p[k];
            }
        }
        out.low.channels[c].values = std::move(low);
        for (std::size_t b = 0; b < edges.size(); ++b) {
            double floor = 0;
            for (std::size_t k : quiet) floor += power[b][k];
            floor = quiet.empty() ? 0.0 : floor / static_cast<double>(quiet.size());
            std::vector<double>& env = out.envelopes[b].channels[c].values;
            for (std::size_t k = 0; k < n; ++k) env[k] = std::sqrt(std::max(0.0, power[b][k] - floor));
        }
    }
    return out;
}

std::vector<double> bandSplitChannelRms(const BandSplit& model, const BandSplit& measured,
                                        const std::vector<std::string>& channels, std::size_t begin, std::size_t end) {
    if (model.low.sampleCount() < end || measured.low.sampleCount() < end ||
        model.envelopes.size() != measured.envelopes.size()) {
        std::ostringstream msg;
        msg << "band split residual: records of " << model.low.sampleCount() << " and " << measured.low.sampleCount()
            << " samples (the window needs " << end << ") and " << model.envelopes.size() << " and "
            << measured.envelopes.size() << " high bands";
        throw ComputationError(msg.str());
    }
    std::vector<double> out;
    for (const std::string& name : channels) {
        const auto& ls = model.low.get(name).values;
        const auto& lm = measured.low.get(name).values;
        double sum = 0;
        for (std::size_t k = begin; k < end; ++k) sum += (ls[k] - lm[k]) * (ls[k] - lm[k]);
        for (std::size_t b = 0; b < model.envelopes.size(); ++b) {
            const auto& es = model.envelopes[b].get(name).values;
            const auto& em = measured.envelopes[b].get(name).values;
            for (std::size_t k = begin; k < end; ++k) sum += (es[k] - em[k]) * (es[k] - em[k]);
        }
        out.push_back(std::sqrt(sum / static_cast<double>(end - begin)));
    }
    return out;
}

}  // namespace forkbench

#include "calibration/band_split_residual.h"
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

BandSplit splitBands(const std::vector<const TimeHistory*>& runs, const BandSplitSettings& s) {
    std::vector<TimeHistory> records;
    for (const TimeHistory* r : runs) records.push_back(cut(*r, s.samples));
    const TimeHistory& first = records.front();
    const double fs = 1.0 / first.sampleStep();
    const std::size_t h = static_cast<std::size_t>(std::lround(0.5 * s.smoothing_s * fs));
    BandSplit out;
    out.low = first;
    out.envelope = first;
    for (std::size_t c = 0; c < first.channels.size(); ++c) {
        std::vector<double> sum(first.sampleCount(), 0.0), power(first.sampleCount(), 0.0);
        for (const TimeHistory& r : records) {
            const std::vector<double>& x = r.channels[c].values;
            const std::vector<double> low = lowpassZeroPhase(x, fs, s.split_hz, s.order);
            std::vector<double> p(x.size());
            for (std::size_t k = 0; k < x.size(); ++k) {
                sum[k] += x[k];
                p[k] = (x[k] - low[k]) * (x[k] - low[k]);
            }
            p = movingAverage(p, h);
            for (std::size_t k = 0; k < x.size(); ++k) power[k] += p[k] / static_cast<double>(records.size());
        }
        for (double& v : sum) v /= static_cast<double>(records.size());
        out.low.channels[c].values = lowpassZeroPhase(sum, fs, s.split_hz, s.order);
        double floor = 0;
        std::size_t n = 0;
        for (std::size_t k = 0; k < power.size(); ++k)
            if (first.time_s[k] >= s.quietBegin_s && first.time_s[k] < s.quietEnd_s) {
                floor += power[k];
                ++n;
            }
        floor = n ? floor / static_cast<double>(n) : 0.0;
        std::vector<double>& env = out.envelope.channels[c].values;
        for (std::size_t k = 0; k < power.size(); ++k) env[k] = std::sqrt(std::max(0.0, power[k] - floor));
    }
    return out;
}

std::vector<double> bandSplitChannelRms(const BandSplit& model, const BandSplit& measured,
                                        const std::vector<std::string>& channels, std::size_t begin, std::size_t end) {
    if (model.low.sampleCount() < end || measured.low.sampleCount() < end) {
        std::ostringstream msg;
        msg << "band split residual: records of " << model.low.sampleCount() << " and " << measured.low.sampleCount()
            << " samples, the window needs " << end;
        throw ComputationError(msg.str());
    }
    std::vector<double> out;
    for (const std::string& name : channels) {
        const auto& ls = model.low.get(name).values;
        const auto& lm = measured.low.get(name).values;
        const auto& es = model.envelope.get(name).values;
        const auto& em = measured.envelope.get(name).values;
        double sum = 0;
        for (std::size_t k = begin; k < end; ++k) sum += (ls[k] - lm[k]) * (ls[k] - lm[k]) + (es[k] - em[k]) * (es[k] - em[k]);
        out.push_back(std::sqrt(sum / static_cast<double>(end - begin)));
    }
    return out;
}

}  // namespace forkbench

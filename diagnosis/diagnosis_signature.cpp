#include "diagnosis/diagnosis_signature.h"
#include "diagnosis/diagnosis_settings.h"
#include "loads/butterworth.h"
#include "measurement/free_fall.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace forkbench {

namespace {

/// The last sample time + 1 of the measured flight of the anchor's axle that begins at or
/// after `from_s` and before `until_s`, or nothing.
std::optional<double> flightEnd(const DiagnosisData& data, bool front, double from_s, double until_s) {
    std::optional<double> end;
    for (const std::string& name :
         TestDefinition::verticalChannels(front ? data.test.front_sensors : data.test.rear_sensors)) {
        const Channel* c = data.average.find(name);
        if (!c) continue;
        for (const FreeFallPlateau& p : findFreeFallPlateaus(data.average.time_s, c->values))
            if (p.begin_s >= from_s && p.begin_s < until_s) end = std::max(end.value_or(p.end_s), p.end_s);
    }
    return end;
}

std::string hzText(double f) { return numberText(f); }

/// x band-passed to the signature's part below the split (zero-phase, the split's order).
std::vector<double> bandPassLow(std::vector<double> x, const ResolvedSignature& s, double fs, int order) {
    if (s.lowPass_hz > 0) x = lowpassZeroPhase(x, fs, s.lowPass_hz, order);
    if (s.highPass_hz > 0) {
        const std::vector<double> below = lowpassZeroPhase(x, fs, s.highPass_hz, order);
        for (std::size_t k = 0; k < x.size(); ++k) x[k] -= below[k];
    }
    return x;
}

}  // namespace

ResolvedSignature resolveSignature(const std::string& id, const ExtensionSignature& declared, const DiagnosisData& data) {
    ResolvedSignature r;
    r.declared = declared;
    for (const std::string& c : declared.channels)
        if (std::find(data.channels.begin(), data.channels.end(), c) != data.channels.end()) r.channels.push_back(c);
    if (r.channels.empty()) throw InputError("extension " + id + ": the dataset has none of its signature's channels");

    // Windows: sample ranges inside the compared window [begin, end).
    const std::vector<double>& t = data.average.time_s;
    const double windowEnd_s = t[data.end - 1];
    const double tf = data.windows.frontImpact_s, tr = data.windows.rearImpact_s;
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    auto sampleAt = [&](double time_s) {
        const auto it = std::lower_bound(t.begin(), t.end(), time_s);
        return static_cast<std::size_t>(it - t.begin());
    };
    for (const SignatureWindow& w : declared.windows) {
        const bool front = w.anchor == SignatureAnchor::FrontImpact;
        const double anchor = front ? tf : tr;
        double close = anchor + w.ringing_s;
        if (w.untilEnd) {
            close = windowEnd_s;
        } else if (w.length_s > 0) {
            close = anchor + w.length_s;
        } else if (const auto landed = flightEnd(data, front, anchor, front ? tr : windowEnd_s)) {
            close = *landed + w.ringing_s;
        }
        const std::size_t a = std::max(data.begin, sampleAt(anchor - w.before_s));
        const std::size_t b = std::min(data.end, sampleAt(close));
        if (a < b) spans.push_back({a, b});
    }
    std::sort(spans.begin(), spans.end());
    for (const auto& s : spans) {
        if (!r.spans.empty() && s.first <= r.spans.back().second)
            r.spans.back().second = std::max(r.spans.back().second, s.second);
        else
            r.spans.push_back(s);
    }
    for (const auto& s : r.spans) r.windowSeconds += static_cast<double>(s.second - s.first) * data.average.sampleStep();
    if (r.spans.empty()) throw InputError("extension " + id + ": its signature's windows miss the compared window");

    // Band.
    const double split = data.split.split_hz;
    const double top = data.split.top_hz > 0 ? data.split.top_hz : 0.5 / data.average.sampleStep();
    const double low_hz = std::max(0.0, declared.low_hz);
    const double high_hz = declared.high_hz > 0 ? std::min(declared.high_hz, top) : top;
    if (!(high_hz > low_hz)) throw InputError("extension " + id + ": its signature's band is empty on this dataset");
    if (low_hz < split) {
        r.low = true;
        r.highPass_hz = low_hz > 0 ? low_hz : 0.0;
        r.lowPass_hz = high_hz < split ? high_hz : 0.0;
    }
    const std::vector<double> edges = highBandEdges(data.split);
    for (std::size_t b = 0; b < edges.size(); ++b) {
        const double a = edges[b], e = b + 1 < edges.size() ? edges[b + 1] : top;
        if (std::min(e, high_hz) > std::max(a, low_hz)) r.envelopes.push_back(b);
    }
    const double shownLow = r.low ? low_hz : (r.envelopes.empty() ? low_hz : std::max(low_hz, edges[r.envelopes[0]]));
    r.bandText = hzText(shownLow) + "-" + hzText(high_hz) + " Hz";
    return r;
}

double signatureResidualRms(const DiagnosisData& data, const ResolvedSignature& s, const BandSplit& model,
                            const BandSplit& measured) {
    const double fs = 1.0 / data.average.sampleStep();
    const int order = data.split.order;
    double sum = 0;
    std::size_t count = 0;
    for (const std::string& name : s.channels) {
        std::vector<double> low;
        if (s.low) {
            const std::vector<double>& ls = model.low.get(name).values;
            const std::vector<double>& lm = measured.low.get(name).values;
            const std::size_t n = std::min(ls.size(), lm.size());
            low.resize(n);
            for (std::size_t k = 0; k < n; ++k) low[k] = ls[k] - lm[k];
            low = bandPassLow(std::move(low), s, fs, order);
        }
        std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>> bands;
        for (std::size_t band : s.envelopes)
            bands.push_back({&model.envelopes[band].get(name).values, &measured.envelopes[band].get(name).values});
        for (const auto& [a, b] : s.spans) {
            for (std::size_t k = a; k < b; ++k) {
                double e2 = 0;
                if (s.low) e2 += low.at(k) * low.at(k);
                for (const auto& [es, em] : bands) {
                    const double d = es->at(k) - em->at(k);
                    e2 += d * d;
                }
                sum += e2;
                ++count;
            }
        }
    }
    if (count == 0) throw ComputationError("signature residual: no sample in its window");
    return std::sqrt(sum / static_cast<double>(count));
}

std::vector<double> signatureLevel(const DiagnosisData& data, const ResolvedSignature& s, const BandSplit& bands) {
    const double fs = 1.0 / data.average.sampleStep();
    std::vector<double> sum(data.end - data.begin, 0.0);
    for (const std::string& name : s.channels) {
        std::vector<double> low;
        if (s.low) low = bandPassLow(bands.low.get(name).values, s, fs, data.split.order);
        for (std::size_t k = data.begin; k < data.end; ++k) {
            double e2 = s.low ? low.at(k) * low.at(k) : 0.0;
            for (std::size_t band : s.envelopes) {
                const double e = bands.envelopes[band].get(name).values.at(k);
                e2 += e * e;
            }
            sum[k - data.begin] += e2;
        }
    }
    for (double& v : sum) v = std::sqrt(v / static_cast<double>(s.channels.size()));
    return sum;
}

}  // namespace forkbench

#include "calibration/record_high_band.h"

#include "common/errors.h"
#include "common/number_format.h"
#include "common/sample_statistics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

/// The named channels of `h` only (the band split filters every channel it is given).
TimeHistory onlyChannels(const TimeHistory& h, const std::vector<std::string>& names) {
    TimeHistory out;
    out.time_s = h.time_s;
    for (const std::string& n : names) out.channels.push_back(h.get(n));
    return out;
}

/// sqrt(mean_k sum_b e^2) of one channel's envelopes.
double envelopeRms(const std::vector<std::vector<double>>& bands) {
    double s = 0;
    std::size_t n = 0;
    for (const auto& b : bands) {
        for (double x : b) s += x * x;
        n = b.size();
    }
    return n ? std::sqrt(s / static_cast<double>(n)) : 0.0;
}

/// The envelopes of the mean power of several runs (or of one record) at the samples.
BandEnvelopes envelopesOfRuns(const RecordHighBand& h, const std::vector<const TimeHistory*>& runs) {
    std::vector<TimeHistory> selected;
    for (const TimeHistory* r : runs) selected.push_back(onlyChannels(*r, h.channels));
    std::vector<const TimeHistory*> pointers;
    for (const TimeHistory& r : selected) pointers.push_back(&r);
    const BandSplit split = splitBands(pointers, h.split);
    BandEnvelopes out(h.channels.size());
    for (std::size_t c = 0; c < h.channels.size(); ++c)
        for (const TimeHistory& band : split.envelopes) {
            const std::vector<double>& e = band.get(h.channels[c]).values;
            std::vector<double> picked;
            picked.reserve(h.samples.size());
            for (std::size_t k : h.samples) picked.push_back(e[k]);
            out[c].push_back(std::move(picked));
        }
    return out;
}

/// The residual scale of channel c: w_h / (rms of its record channel sqrt(K_h C)).
double scaleOf(const RecordHighBand& h, std::size_t c, const std::vector<double>& recordRms, double weight) {
    const double Kh = static_cast<double>(h.samples.size()), C = static_cast<double>(recordRms.size());
    return weight / (recordRms[h.scaleChannel[c]] * std::sqrt(Kh * C));
}

}  // namespace

std::size_t RecordHighBand::residualCount() const {
    std::size_t n = 0;
    for (const auto& bands : fit) n += bands.size() * samples.size();
    return n;
}

RecordHighBand makeRecordHighBand(const RunSplit& split, const TestDefinition& test,
                                  const std::vector<std::string>& recordChannels, const RecordObjectiveSpec& spec,
                                  double frontImpact_s, double windowBegin_s, double windowEnd_s) {
    RecordHighBand h;
    if (!(spec.highBandWeight > 0)) return h;
    if (!(test.lowpass_hz > 2 * spec.highBandSplit_hz))
        throw InputError(test.folder + ": the record objective's high band starts at " +
                         formatSignificant(spec.highBandSplit_hz, 3) + " Hz (calibration spec record.high_band_split_hz), "
                         "the rig's low-pass at " + formatSignificant(test.lowpass_hz, 3) +
                         " Hz leaves less than an octave above it; set high_band_weight 0 for this rig");
    h.split = rigBandSplit(test.lowpass_hz, frontImpact_s);
    h.split.split_hz = spec.highBandSplit_hz;
    const TimeHistory& avg = split.fitAverage;
    h.samples = sampleIndicesEvery(avg, windowBegin_s, windowEnd_s, spec.highBandStep_s);
    // Each record channel, and with spec.highBandForeAft its sensor's fore-aft channel where
    // the dataset has it, scaled by the record channel's RMS.
    for (std::size_t c = 0; c < recordChannels.size(); ++c) {
        h.channels.push_back(recordChannels[c]);
        h.scaleChannel.push_back(c);
    }
    if (spec.highBandForeAft)
        for (std::size_t c = 0; c < recordChannels.size(); ++c) {
            const std::string& name = recordChannels[c];
            if (name.size() < 3 || name.compare(name.size() - 3, 3, "_az") != 0) continue;
            const std::string foreAft = name.substr(0, name.size() - 3) + "_ax";
            if (!avg.find(foreAft) || std::find(h.channels.begin(), h.channels.end(), foreAft) != h.channels.end())
                continue;
            h.channels.push_back(foreAft);
            h.scaleChannel.push_back(c);
        }
    h.fit = envelopesOfRuns(h, split.odd);
    h.heldout = envelopesOfRuns(h, split.even);
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
        h.fitRms.push_back(envelopeRms(h.fit[c]));
        h.heldoutRms.push_back(envelopeRms(h.heldout[c]));
        if (!(h.fitRms[c] > 0))
            throw InputError(test.folder + ": the record objective's channel \"" + h.channels[c] +
                             "\" has no energy above " + formatSignificant(spec.highBandSplit_hz, 3) +
                             " Hz over the window (above its approach's noise floor); set high_band_weight 0");
    }
    return h;
}

BandEnvelopes highBandEnvelopes(const RecordHighBand& h, const TimeHistory& record) {
    if (h.empty()) return {};
    if (record.sampleCount() <= h.samples.back()) {
        std::ostringstream msg;
        msg << "record objective: the record has " << record.sampleCount() << " samples, the high band's window needs "
            << h.samples.back() + 1;
        throw ComputationError(msg.str());
    }
    return envelopesOfRuns(h, {&record});
}

void appendHighBandResiduals(std::vector<double>& r, const RecordHighBand& h, const TimeHistory& simulated,
                             const std::vector<double>& recordRms, double weight) {
    if (h.empty()) return;
    const BandEnvelopes e = highBandEnvelopes(h, simulated);
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
        const double scale = scaleOf(h, c, recordRms, weight);
        for (std::size_t b = 0; b < h.fit[c].size(); ++b)
            for (std::size_t k = 0; k < h.samples.size(); ++k) r.push_back((e[c][b][k] - h.fit[c][b][k]) * scale);
    }
}

void appendHighBandNoise(std::vector<double>& noise, const RecordHighBand& h, const RunSplit& split,
                         const std::vector<double>& recordRms, double weight) {
    if (h.empty()) return;
    const double step = split.fitAverage.sampleStep();
    const double spacing_s = static_cast<double>(h.samples.size() > 1 ? h.samples[1] - h.samples[0] : 1) * step;
    // Envelope samples closer than their correlation length are not independent: the
    // smoothing span plus the band's own, 1 / bandwidth (the power of a band-limited signal
    // fluctuates no faster than its band is wide).
    const std::vector<double> edges = highBandEdges(h.split);
    const double top = h.split.top_hz > 0 ? h.split.top_hz : 0.5 / step;
    auto inflation = [&](std::size_t b) {
        const double width_hz = (b + 1 < edges.size() ? edges[b + 1] : top) - edges[b];
        return std::sqrt(std::max(1.0, (h.split.smoothing_s + 1.0 / width_hz) / spacing_s));
    };
    std::vector<BandEnvelopes> perRun;
    for (const TimeHistory* r : split.odd) perRun.push_back(envelopesOfRuns(h, {r}));
    const double n = static_cast<double>(split.odd.size());
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
        const double scale = scaleOf(h, c, recordRms, weight);
        for (std::size_t b = 0; b < h.fit[c].size(); ++b)
            for (std::size_t k = 0; k < h.samples.size(); ++k) {
                std::vector<double> v;
                for (const BandEnvelopes& run : perRun) v.push_back(run[c][b][k]);
                noise.push_back(meanAndStdDev(v).second / std::sqrt(n) * inflation(b) * scale);
            }
    }
}

std::vector<double> highBandRelativeRms(const RecordHighBand& h, const TimeHistory& simulated, bool heldout) {
    std::vector<double> out;
    if (h.empty()) return out;
    const BandEnvelopes e = highBandEnvelopes(h, simulated);
    const BandEnvelopes& m = heldout ? h.heldout : h.fit;
    const std::vector<double>& mRms = heldout ? h.heldoutRms : h.fitRms;
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
        double se = 0;
        for (std::size_t b = 0; b < e[c].size(); ++b)
            for (std::size_t k = 0; k < h.samples.size(); ++k) se += (e[c][b][k] - m[c][b][k]) * (e[c][b][k] - m[c][b][k]);
        out.push_back(std::sqrt(se / static_cast<double>(h.samples.size())) / mRms[c]);
    }
    return out;
}

}  // namespace forkbench

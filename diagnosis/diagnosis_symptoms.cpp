#include "diagnosis/diagnosis_symptoms.h"
#include "diagnosis/diagnosis_settings.h"
#include "measurement/feature_spectra.h"
#include "measurement/free_fall.h"
#include "loads/fir_filter.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

namespace {
constexpr const DiagnosisSettings& kS = kDiagnosisSettings;

double bandRms(const std::vector<double>& x, const std::vector<double>& t, double begin_s, double end_s) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
        if (t[k] >= begin_s && t[k] < end_s) {
            sum += x[k] * x[k];
            ++n;
        }
    return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

/// The vertical channels searched for unexplained lines: the first front and the first rear
/// hub, and every sensor that is not a hub (the chassis, the seat).
std::vector<std::string> lineChannels(const TestDefinition& test) {
    std::vector<std::string> names;
    if (!test.front_sensors.empty()) names.push_back(test.front_sensors.front() + "_az");
    if (!test.rear_sensors.empty()) names.push_back(test.rear_sensors.front() + "_az");
    const std::vector<std::string> hubs = test.hubSensors();
    for (const auto& s : test.sensors)
        if (std::find(hubs.begin(), hubs.end(), s) == hubs.end()) names.push_back(s + "_az");
    return names;
}

double overlap(const std::vector<FreeFallPlateau>& a, const std::vector<FreeFallPlateau>& b) {
    double total = 0;
    for (const auto& p : a) {
        double covered = 0;
        for (const auto& q : b) covered += std::max(0.0, std::min(p.end_s, q.end_s) - std::max(p.begin_s, q.begin_s));
        total += std::max(0.0, p.duration_s() - covered);
    }
    return total;
}
}  // namespace

std::vector<Symptom> analyseResiduals(const DiagnosisData& d, const TimeHistory& sim, const std::vector<Mode>& modes) {
    std::vector<Symptom> out;
    const TimeHistory& m = d.average;
    const double fs = d.test.sample_rate_hz;
    const std::vector<double> rms = channelRmsResidual(d, sim, m);
    for (std::size_t c = 0; c < d.channels.size(); ++c) out.push_back({"residual_rms", d.channels[c], rms[c], "m/s^2"});

    // Truncated views of the window for filtering: the simulated record may be shorter.
    const std::size_t n = std::min(sim.sampleCount(), m.sampleCount());
    const std::vector<double> t(m.time_s.begin(), m.time_s.begin() + static_cast<long>(n));
    const double tf = d.windows.frontImpact_s, tr = d.windows.rearImpact_s;
    for (const std::string& name : d.channels) {
        const auto& sv = sim.get(name).values;
        const auto& mv = m.get(name).values;
        double ps = 0, pm = 0;
        for (std::size_t k = d.begin; k < d.end; ++k) {
            ps = std::max(ps, std::abs(sv[k]));
            pm = std::max(pm, std::abs(mv[k]));
        }
        out.push_back({"peak_error", name, ps - pm, "m/s^2"});

        const std::vector<double> s(sv.begin(), sv.begin() + static_cast<long>(n));
        const std::vector<double> mm(mv.begin(), mv.begin() + static_cast<long>(n));
        const double centre = 0.5 * (kS.burstLow_hz + kS.burstHigh_hz), width = kS.burstHigh_hz - kS.burstLow_hz;
        const std::vector<double> hs = bandpassZeroPhase(s, fs, centre, width, kS.burstTransition_hz);
        const std::vector<double> hm = bandpassZeroPhase(mm, fs, centre, width, kS.burstTransition_hz);
        out.push_back({"hf_burst_excess_front", name,
                       bandRms(hm, t, tf, tf + kS.burstSpan_s) - bandRms(hs, t, tf, tf + kS.burstSpan_s), "m/s^2"});
        out.push_back({"hf_burst_excess_rear", name,
                       bandRms(hm, t, tr, tr + kS.burstSpan_s) - bandRms(hs, t, tr, tr + kS.burstSpan_s), "m/s^2"});

        if (d.test.isHubVertical(name)) {
            const auto fm = findFreeFallPlateaus(t, mm);
            const auto fsim = findFreeFallPlateaus(t, s);
            out.push_back({"free_fall_measured_only", name, overlap(fm, fsim), "s"});
            out.push_back({"free_fall_model_only", name, overlap(fsim, fm), "s"});
        }
    }
    // Spectral lines of the measured hubs, chassis and seat (vertical) no mode explains.
    for (const std::string& name : lineChannels(d.test)) {
        if (!m.find(name)) continue;
        const double end_s = m.time_s.back();
        if (end_s - tf < 1.0) continue;
        const Psd p = calcChannelPsd(m, name, tf, end_s, 1.0);
        std::vector<std::pair<double, double>> lines;  // density, frequency
        for (std::size_t k = 2; k + 2 < p.frequency_hz.size(); ++k) {
            const double f = p.frequency_hz[k];
            if (f < kS.lineMin_hz || f > kS.lineMax_hz) continue;
            const double v = p.density[k];
            if (!(v > p.density[k - 1] && v >= p.density[k + 1])) continue;
            std::vector<double> local;
            for (std::size_t j = (k > 10 ? k - 10 : 0); j < std::min(p.density.size(), k + 11); ++j)
                local.push_back(p.density[j]);
            std::nth_element(local.begin(), local.begin() + static_cast<long>(local.size() / 2), local.end());
            if (!(v >= kS.lineProminence * local[local.size() / 2])) continue;
            bool explained = false;
            for (const Mode& mode : modes)
                explained = explained || std::abs(mode.frequency_hz - f) <= kS.lineModeTolerance * f;
            if (!explained) lines.push_back({v, f});
        }
        std::sort(lines.begin(), lines.end(), [](auto& a, auto& b) { return a.first > b.first; });
        for (std::size_t i = 0; i < lines.size() && i < static_cast<std::size_t>(kS.linesPerChannel); ++i)
            out.push_back({"unexplained_spectral_line", name, lines[i].second, "Hz"});
    }
    return out;
}

std::vector<Symptom> runScatterSymptoms(const DiagnosisData& d) {
    std::vector<Symptom> out;
    const RunRepeatability r = calcRunRepeatability(d.runs);
    for (const ChannelRepeatability& c : r.channels) out.push_back({"run_to_run_std", c.channel, c.stdDevRms_mps2, "m/s^2"});
    // The alignment's offsets are centred, so their RMS is the runs' timing scatter.
    double front = 0, rear = 0;
    for (const RunOffsets& o : d.runOffsets) {
        front += o.front_s * o.front_s;
        rear += o.rear_s * o.rear_s;
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, d.runOffsets.size()));
    out.push_back({"front_impact_timing_std", "all", 1e3 * std::sqrt(front / n), "ms"});
    out.push_back({"rear_impact_timing_std", "all", 1e3 * std::sqrt(rear / n), "ms"});
    return out;
}

}  // namespace forkbench

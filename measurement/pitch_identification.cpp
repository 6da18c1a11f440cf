#include "measurement/pitch_identification.h"

#include "measurement/damped_sine_fit.h"
#include "common/errors.h"
#include "loads/butterworth.h"
#include "loads/fft.h"
#include "loads/fir_filter.h"
#include "loads/spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

namespace forkbench {

namespace {

const double kPi = std::acos(-1.0);

struct Decimated {
    std::vector<std::vector<double>> channels;  // the front hubs, then the rear ones
    std::size_t frontCount = 0;
    double rate_hz = 0;
    double start_s = 0;
};

Decimated decimateHubs(const TimeHistory& h, const PitchIdentificationOptions& o) {
    const double step = h.sampleStep();
    if (!(step > 0)) throw InputError("pitch identification: the time history has fewer than two samples");
    const double fs = 1.0 / step;
    const auto factor = static_cast<std::size_t>(std::max(1.0, std::floor(fs / (8.0 * o.maxFrequency_hz))));
    Decimated d;
    d.rate_hz = fs / static_cast<double>(factor);
    d.start_s = h.time_s.front();
    if (o.front.empty() || o.rear.empty() || o.front.size() > 2 || o.rear.size() > 2)
        throw InputError("pitch identification: each axle needs one or two hub channels (front " +
                         std::to_string(o.front.size()) + ", rear " + std::to_string(o.rear.size()) +
                         "): name them in test.json's front_sensors and rear_sensors");
    d.frontCount = o.front.size();
    std::vector<std::string> names = o.front;
    names.insert(names.end(), o.rear.begin(), o.rear.end());
    for (const std::string& name : names) {
        const std::vector<double>& x = h.get(name).values;
        const std::vector<double> smooth = factor > 1 ? lowpassZeroPhase(x, fs, 0.25 * d.rate_hz, 4) : x;
        std::vector<double> out;
        for (std::size_t k = 0; k < smooth.size(); k += factor) out.push_back(smooth[k]);
        d.channels.push_back(std::move(out));
    }
    return d;
}

/// The two lines f1 < f2 with their spectral peak estimates.
std::pair<double, double> findTwoLines(const Decimated& d, std::size_t begin, const PitchIdentificationOptions& o) {
    const std::size_t n = d.channels.front().size() - begin;
    const std::size_t length = findFastFftLength(std::max(n, static_cast<std::size_t>(std::ceil(d.rate_hz / 0.005))));
    AmplitudeSpectrum combined;
    for (const auto& x : d.channels) {
        const std::vector<double> segment(x.begin() + static_cast<std::ptrdiff_t>(begin), x.end());
        const AmplitudeSpectrum s = calcAmplitudeSpectrum(segment, d.rate_hz, length, SpectralWindow::Hann);
        if (combined.amplitude.empty()) {
            combined.frequency_hz = s.frequency_hz;
            combined.amplitude.assign(s.amplitude.size(), 0.0);
        }
        for (std::size_t k = 0; k < s.amplitude.size(); ++k) combined.amplitude[k] += s.amplitude[k] * s.amplitude[k];
    }
    for (double& a : combined.amplitude) a = std::sqrt(a);
    const std::vector<SpectrumPeak> peaks = findSpectrumPeaks(combined, o.minFrequency_hz, o.maxFrequency_hz);
    const double mainLobe_hz = 2.0 * d.rate_hz / static_cast<double>(n);
    for (std::size_t k = 1; k < peaks.size(); ++k) {
        if (peaks[k].amplitude < o.minLineRatio * peaks[0].amplitude) break;  // sorted by amplitude
        if (std::abs(peaks[k].frequency_hz - peaks[0].frequency_hz) >= mainLobe_hz)
            return std::minmax(peaks[0].frequency_hz, peaks[k].frequency_hz);
    }
    std::ostringstream msg;
    msg << "pitch identification: the hub spectra on [" << d.start_s + static_cast<double>(begin) / d.rate_hz
        << " s, end] show fewer than two resonance lines in [" << o.minFrequency_hz << ", "
        << o.maxFrequency_hz << "] Hz (lines " << mainLobe_hz << " Hz apart or more, the weaker at least "
        << o.minLineRatio << " of the stronger)";
    throw ComputationError(msg.str());
}

double phaseDeg(std::complex<double> z) { return std::arg(z) * 180.0 / kPi; }

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (std::size_t k = 0; k < a.size(); ++k) { ma += a[k]; mb += b[k]; }
    ma /= static_cast<double>(a.size());
    mb /= static_cast<double>(b.size());
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        ab += (a[k] - ma) * (b[k] - mb);
        aa += (a[k] - ma) * (a[k] - ma);
        bb += (b[k] - mb) * (b[k] - mb);
    }
    return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

ModeLineEvidence describeLine(const DampedSineFit& fit, std::size_t line, const std::vector<std::vector<double>>& filtered,
                              std::size_t begin, double spectralPeak_hz, std::size_t frontCount) {
    ModeLineEvidence e;
    e.frequency_hz = fit.lines[line].frequency_hz;
    e.spectralPeak_hz = spectralPeak_hz;
    e.decayRate_1ps = fit.lines[line].decayRate_1ps;
    const double w = 2.0 * kPi * e.frequency_hz;
    e.dampingRatio = e.decayRate_1ps / std::hypot(e.decayRate_1ps, w);
    std::complex<double> frontRear = 0, frontPair = 0, rearPair = 0;
    double ff = 0, rr = 0;
    const std::size_t nf = frontCount, nh = fit.amplitude.size();
    // An axle's signal is the mean of its hubs; its pair phase, left against right, is 0 for
    // an axle with one sensor.
    auto axleMean = [&](auto get, std::size_t from, std::size_t to) {
        decltype(get(0)) sum = 0;
        for (std::size_t h = from; h < to; ++h) sum += get(h);
        return sum / static_cast<double>(to - from);
    };
    for (std::size_t s = 0; s < fit.amplitude.front().size(); ++s) {
        auto amp = [&](std::size_t h) { return fit.amplitude[h][s][line]; };
        const std::complex<double> front = axleMean(amp, 0, nf), rear = axleMean(amp, nf, nh);
        frontRear += front * std::conj(rear);
        if (nf == 2) frontPair += amp(0) * std::conj(amp(1));
        if (nh - nf == 2) rearPair += amp(nf) * std::conj(amp(nf + 1));
        ff += std::norm(front);
        rr += std::norm(rear);
    }
    e.frontRearPhase_deg = phaseDeg(frontRear);
    e.frontPairPhase_deg = nf == 2 ? phaseDeg(frontPair) : 0.0;
    e.rearPairPhase_deg = nh - nf == 2 ? phaseDeg(rearPair) : 0.0;
    e.modalConsistency = ff > 0 && rr > 0 ? std::abs(frontRear) / std::sqrt(ff * rr) : 0.0;
    e.frontAmplitude_mps2 = std::sqrt(ff);
    e.rearAmplitude_mps2 = std::sqrt(rr);
    // Line-isolated data: band-passed hubs less the other lines' fitted parts.
    std::vector<double> front, rear;
    for (std::size_t k = begin; k < filtered.front().size(); ++k) {
        auto isolated = [&](std::size_t h) {
            double x = filtered[h][k];
            for (std::size_t j = 0; j < fit.lines.size(); ++j)
                if (j != line) x -= fit.filteredComponent[h][j][k];
            return x;
        };
        front.push_back(axleMean(isolated, 0, nf));
        rear.push_back(axleMean(isolated, nf, nh));
    }
    e.frontRearCorrelation = correlation(front, rear);
    return e;
}

bool withinOf(double phase_deg, double tolerance_deg) { return std::abs(phase_deg) <= tolerance_deg; }

}  // namespace

PitchIdentification identifyPitchAndBounce(const TimeHistory& hubs, double analysisStart_s,
                                           const std::vector<double>& onsetTimes_s,
                                           const PitchIdentificationOptions& options) {
    if (!(options.minFrequency_hz > 0 && options.maxFrequency_hz > options.minFrequency_hz)) {
        std::ostringstream msg;
        msg << "pitch identification: search band [" << options.minFrequency_hz << ", "
            << options.maxFrequency_hz << "] Hz is empty";
        throw InputError(msg.str());
    }
    const Decimated d = decimateHubs(hubs, options);
    const std::size_t n = d.channels.front().size();
    const double end_s = hubs.time_s.back() + hubs.sampleStep();
    const double position = (analysisStart_s - d.start_s) * d.rate_hz;
    if (!(analysisStart_s >= d.start_s && analysisStart_s < end_s)) {
        std::ostringstream msg;
        msg << "pitch identification: analysis start " << analysisStart_s << " s lies outside the record ["
            << d.start_s << ", " << end_s << ") s";
        throw InputError(msg.str());
    }
    const auto begin = static_cast<std::size_t>(std::ceil(position - 1e-9));
    const auto [f1, f2] = findTwoLines(d, begin, options);

    PitchIdentification out;
    const double separation = f2 - f1;
    const double margin = std::min(separation, 0.5 * f1);
    out.bandCentre_hz = 0.5 * (f1 + f2);
    out.bandWidth_hz = separation + 2.0 * margin;
    out.bandTransition_hz = margin;
    const std::vector<double> taps = designFirBandpass(out.bandCentre_hz, out.bandWidth_hz, d.rate_hz, margin);

    DampedSineProblem problem;
    for (const auto& x : d.channels) problem.channels.push_back(applyFirZeroPhase(taps, x));
    problem.sampleRate_hz = d.rate_hz;
    problem.startTime_s = d.start_s;
    problem.onsetTimes_s = onsetTimes_s;
    problem.fitBegin = begin;
    problem.fitEnd = n;
    problem.minFrequency_hz = options.minFrequency_hz;
    problem.maxFrequency_hz = options.maxFrequency_hz;
    problem.filter = [&taps](const std::vector<double>& x) { return applyFirZeroPhase(taps, x); };
    const double initialDampingRatio = 0.03;
    const DampedSineFit fit = fitDampedSines(
        problem, {{f1, initialDampingRatio * 2.0 * kPi * f1}, {f2, initialDampingRatio * 2.0 * kPi * f2}});

    const ModeLineEvidence line1 = describeLine(fit, 0, problem.channels, begin, f1, d.frontCount);
    const ModeLineEvidence line2 = describeLine(fit, 1, problem.channels, begin, f2, d.frontCount);
    const bool firstIsPitch = std::abs(line1.frontRearPhase_deg) > std::abs(line2.frontRearPhase_deg);
    out.pitch = firstIsPitch ? line1 : line2;
    out.bounce = firstIsPitch ? line2 : line1;
    out.pitch_hz = out.pitch.frequency_hz;
    out.bounce_hz = out.bounce.frequency_hz;
    const double tol = options.pairPhaseTolerance_deg;
    out.patternConsistent = std::abs(out.pitch.frontRearPhase_deg) > 90.0 && std::abs(out.bounce.frontRearPhase_deg) < 90.0;
    for (const ModeLineEvidence* e : {&out.pitch, &out.bounce})
        out.patternConsistent = out.patternConsistent && withinOf(e->frontPairPhase_deg, tol) && withinOf(e->rearPairPhase_deg, tol);
    out.analysisRate_hz = d.rate_hz;
    out.analysisStart_s = analysisStart_s;
    out.analysisEnd_s = end_s;
    out.onsetTimes_s = onsetTimes_s;
    out.fitExplainedFraction = fit.explainedFraction;
    out.fitConverged = fit.converged;
    return out;
}

}  // namespace forkbench

#include "calibration/record_objective.h"

#include "common/errors.h"
#include "common/number_format.h"
#include "common/sample_statistics.h"
#include "loads/butterworth.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

double relativeError_pct(double model, double measured) { return 100.0 * (model - measured) / measured; }

double rmsOf(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

RecordFeatures calcRecordFeatures(const TimeHistory& record, const TestDefinition& test, double wheelbase_m) {
    RecordFeatures f;
    const FeatureDefinition definition = featureDefinitionFor(test);
    const PeakFeatures peaks = extractPeakFeatures(record, test, wheelbase_m, definition);
    const FeatureWindows& w = peaks.windows;
    f.pk1_mps2 = peaks.pk1.value_mps2;
    f.pk2_mps2 = peaks.pk2.value_mps2;
    try {
        std::vector<double> onsets{w.frontImpact_s};
        if (w.rearImpact_s < w.recordEnd_s) onsets.push_back(w.rearImpact_s);
        const PitchIdentification id = identifyPitchAndBounce(record, w.frontImpact_s, onsets, definition.pitch);
        f.linesFound = true;
        f.pitch_hz = id.pitch_hz;
        f.bounce_hz = id.bounce_hz;
        f.patternConsistent = id.patternConsistent;
    } catch (const ComputationError& e) {
        f.linesError = e.what();
    }
    return f;
}

RecordFeatures recordFeaturesOf(const SimulationOutcome& o) {
    RecordFeatures f;
    f.pk1_mps2 = o.pk1.value_mps2;
    f.pk2_mps2 = o.pk2.value_mps2;
    if (o.pitchSignal) {
        f.linesFound = true;
        f.pitch_hz = o.pitchSignal->pitch_hz;
        f.bounce_hz = o.pitchSignal->bounce_hz;
        f.patternConsistent = o.pitchSignal->patternConsistent;
    } else {
        f.linesError = o.pitchSignalError;
    }
    return f;
}

std::vector<std::vector<double>> conditionRecord(const RecordTargets& t, const RecordObjectiveSpec& spec,
                                                 const TimeHistory& record) {
    if (t.samples.empty() || record.sampleCount() <= t.samples.back()) {
        std::ostringstream msg;
        msg << "record objective: the record has " << record.sampleCount() << " samples, the window [" << t.window_begin_s
            << ", " << t.window_end_s << "] s needs " << (t.samples.empty() ? 0 : t.samples.back() + 1);
        throw ComputationError(msg.str());
    }
    const double rate_hz = 1.0 / record.sampleStep();
    std::vector<std::vector<double>> out;
    for (const std::string& name : t.channels) {
        const std::vector<double> filtered = lowpassZeroPhase(record.get(name).values, rate_hz, spec.lowpass_hz,
                                                              spec.lowpassOrder);
        std::vector<double> picked;
        picked.reserve(t.samples.size());
        for (std::size_t k : t.samples) picked.push_back(filtered[k]);
        out.push_back(std::move(picked));
    }
    return out;
}

RecordTargets makeRecordTargets(const MeasuredDataset& dataset, const RunSplit& split, double wheelbase_m,
                                const RecordObjectiveSpec& spec) {
    RecordTargets t;
    const TestDefinition& test = dataset.test;
    const TimeHistory& avg = split.fitAverage;
    const double step = avg.sampleStep();
    t.windows = calcFeatureWindows(test, wheelbase_m, avg.time_s.back() + step);
    t.channels = resolveChannelRoles(spec.channels, test, "calibration spec record.channels");
    for (const std::string& c : t.channels)
        if (!avg.find(c)) throw InputError(test.folder + "/average.csv: the record objective's channel \"" + c +
                                           "\" is not a column (calibration spec record.channels)");
    t.window_begin_s = t.windows.frontImpact_s + spec.beginAfterFrontImpact_s;
    t.window_end_s = t.windows.rearImpact_s + spec.endAfterRearImpact_s;
    if (!(t.window_begin_s >= 0 && t.window_end_s <= avg.time_s.back() && t.window_begin_s < t.window_end_s)) {
        std::ostringstream msg;
        msg << "calibration spec: record: the window [t_f + " << spec.beginAfterFrontImpact_s << ", t_r + "
            << spec.endAfterRearImpact_s << "] = [" << t.window_begin_s << ", " << t.window_end_s
            << "] s must lie inside the record [0, " << avg.time_s.back() << "] s of " << test.folder;
        throw InputError(msg.str());
    }
    t.samples = sampleIndicesEvery(avg, t.window_begin_s, t.window_end_s, spec.residualStep_s);

    t.fit = conditionRecord(t, spec, split.fitAverage);
    t.heldout = conditionRecord(t, spec, split.heldoutAverage);
    for (const auto& c : t.fit) t.fitRms.push_back(rmsOf(c));
    for (const auto& c : t.heldout) t.heldoutRms.push_back(rmsOf(c));
    for (std::size_t c = 0; c < t.channels.size(); ++c)
        if (!(t.fitRms[c] > 0))
            throw InputError(test.folder + ": the record objective's channel \"" + t.channels[c] +
                             "\" is zero throughout the window");
    t.highBand = makeRecordHighBand(split, test, t.channels, spec, t.windows.frontImpact_s, t.window_begin_s,
                                    t.window_end_s);
    t.fitRuns = static_cast<int>(split.odd.size());
    t.heldoutRuns = static_cast<int>(split.even.size());
    t.fitFeatures = calcRecordFeatures(split.fitAverage, test, wheelbase_m);
    t.heldoutFeatures = calcRecordFeatures(split.heldoutAverage, test, wheelbase_m);
    if (!t.fitFeatures.linesFound)
        throw InputError(test.folder + ": the odd runs' average shows no two body lines for the record objective: " +
                         t.fitFeatures.linesError);

    // A feature is one number out of the record: by default it weighs as much as one
    // independent sample of the low-passed record (2 f_c per second and channel).
    const double windowLength_s = t.window_end_s - t.window_begin_s;
    t.independentSamples = 2.0 * spec.lowpass_hz * windowLength_s * static_cast<double>(t.channels.size());
    t.featureWeight = spec.featureWeight > 0 ? spec.featureWeight : 1.0 / std::sqrt(t.independentSamples);

    // Noise of each residual from the odd runs' scatter.
    const double n = static_cast<double>(split.odd.size());
    const double C = static_cast<double>(t.channels.size());
    const double correlationInflation =
        std::sqrt(std::max(1.0, 1.0 / (static_cast<double>(samplesPer(avg, spec.residualStep_s)) * step) /
                                     (2.0 * spec.lowpass_hz)));
    std::vector<std::vector<std::vector<double>>> perRun;  // run, channel, sample
    for (const TimeHistory* r : split.odd) perRun.push_back(conditionRecord(t, spec, *r));
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
        const double K = static_cast<double>(t.samples.size());
        const double scale = spec.recordWeight / (t.fitRms[c] * std::sqrt(K * C));
        for (std::size_t k = 0; k < t.samples.size(); ++k) {
            std::vector<double> v;
            for (const auto& run : perRun) v.push_back(run[c][k]);
            t.noise.push_back(meanAndStdDev(v).second / std::sqrt(n) * correlationInflation * scale);
        }
    }
    appendHighBandNoise(t.noise, t.highBand, split, t.fitRms, spec.highBandWeight);
    std::vector<double> pk1, pk2, pitch, bounce;
    int missing = 0;
    for (const TimeHistory* r : split.odd) {
        const RecordFeatures f = calcRecordFeatures(*r, test, wheelbase_m);
        pk1.push_back(f.pk1_mps2);
        pk2.push_back(f.pk2_mps2);
        pitch.push_back(f.linesFound ? f.pitch_hz : NAN);
        bounce.push_back(f.linesFound ? f.bounce_hz : NAN);
        if (!f.linesFound) ++missing;
    }
    if (missing)
        t.notes.push_back(std::to_string(missing) + " of the odd runs show no two body lines on their own; the "
                          "lines' scatter comes from the others");
    const RecordFeatures& m = t.fitFeatures;
    const double wf = t.featureWeight;
    t.noise.push_back(meanAndStdDev(pk1).second / std::sqrt(n) * wf / (m.pk1_mps2 * spec.pk1Tolerance_pct / 100));
    t.noise.push_back(meanAndStdDev(pk2).second / std::sqrt(n) * wf / (m.pk2_mps2 * spec.pk2Tolerance_pct / 100));
    const double nLines = std::max(1.0, n - missing);
    t.noise.push_back(meanAndStdDev(pitch).second / std::sqrt(nLines) * wf /
                      (m.pitch_hz * spec.pitchTolerance_pct / 100));
    t.noise.push_back(meanAndStdDev(bounce).second / std::sqrt(nLines) * wf /
                      (m.bounce_hz * spec.bounceTolerance_pct / 100));
    return t;
}

double robustFeatureResidual(double e) { return std::copysign(std::sqrt(std::log1p(e * e)), e); }

std::size_t recordResidualCount(const RecordTargets& t) {
    return t.channels.size() * t.samples.size() + t.highBand.residualCount() + 4;
}

std::vector<double> recordResiduals(const RecordTargets& t, const RecordObjectiveSpec& spec,
                                    const TimeHistory& simulated, const RecordFeatures& f) {
    const std::vector<std::vector<double>> s = conditionRecord(t, spec, simulated);
    std::vector<double> r;
    r.reserve(recordResidualCount(t));
    const double C = static_cast<double>(t.channels.size());
    const double K = static_cast<double>(t.samples.size());
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
        const double scale = spec.recordWeight / (t.fitRms[c] * std::sqrt(K * C));
        for (std::size_t k = 0; k < t.samples.size(); ++k) r.push_back((s[c][k] - t.fit[c][k]) * scale);
    }
    appendHighBandResiduals(r, t.highBand, simulated, t.fitRms, spec.highBandWeight);
    const RecordFeatures& m = t.fitFeatures;
    const double wf = t.featureWeight;
    r.push_back(wf * robustFeatureResidual(relativeError_pct(f.pk1_mps2, m.pk1_mps2) / spec.pk1Tolerance_pct));
    r.push_back(wf * robustFeatureResidual(relativeError_pct(f.pk2_mps2, m.pk2_mps2) / spec.pk2Tolerance_pct));
    if (f.linesFound) {
        r.push_back(wf * robustFeatureResidual(relativeError_pct(f.pitch_hz, m.pitch_hz) / spec.pitchTolerance_pct));
        r.push_back(wf * robustFeatureResidual(relativeError_pct(f.bounce_hz, m.bounce_hz) / spec.bounceTolerance_pct));
    } else {
        r.push_back(wf * robustFeatureResidual(kCalibrationSettings.lineFailureResidual));
        r.push_back(wf * robustFeatureResidual(kCalibrationSettings.lineFailureResidual));
    }
    for (double x : r)
        if (!std::isfinite(x)) throw ComputationError("record objective: a residual is not finite");
    return r;
}

namespace {
/// 1 + 2 sum_k rho(k) up to the first zero crossing of the autocorrelation rho of x.
double integralCorrelationLength(const double* x, std::size_t n) {
    double c0 = 0;
    for (std::size_t i = 0; i < n; ++i) c0 += x[i] * x[i];
    if (!(c0 > 0)) return 1.0;
    double length = 1.0;
    for (std::size_t lag = 1; lag < n; ++lag) {
        double c = 0;
        for (std::size_t i = 0; i + lag < n; ++i) c += x[i] * x[i + lag];
        if (c <= 0) break;
        length += 2.0 * c / c0;
    }
    return length;
}
}  // namespace

std::vector<double> recordUncertainty(const RecordTargets& t, const std::vector<double>& r) {
    std::vector<double> sigma = t.noise;
    if (r.size() != sigma.size()) throw ComputationError("record uncertainty: residual count mismatch");
    const std::size_t K = t.samples.size();
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
        const double* block = r.data() + c * K;
        double ss = 0;
        for (std::size_t k = 0; k < K; ++k) ss += block[k] * block[k];
        const double misfit = std::sqrt(ss / static_cast<double>(K)) * std::sqrt(integralCorrelationLength(block, K));
        for (std::size_t k = 0; k < K; ++k) sigma[c * K + k] = std::max(sigma[c * K + k], misfit);
    }
    // Each channel's band of the high band as one block, like a channel of the record.
    std::size_t at = t.channels.size() * K;
    const std::size_t Kh = t.highBand.samples.size();
    for (const auto& bands : t.highBand.fit)
        for (std::size_t b = 0; b < bands.size(); ++b, at += Kh) {
            double ss = 0;
            for (std::size_t k = 0; k < Kh; ++k) ss += r[at + k] * r[at + k];
            const double misfit =
                std::sqrt(ss / static_cast<double>(Kh)) * std::sqrt(integralCorrelationLength(r.data() + at, Kh));
            for (std::size_t k = 0; k < Kh; ++k) sigma[at + k] = std::max(sigma[at + k], misfit);
        }
    for (std::size_t i = at; i < r.size(); ++i) sigma[i] = std::max(sigma[i], std::fabs(r[i]));
    return sigma;
}

RecordComparison compareRecord(const RecordTargets& t, const RecordObjectiveSpec& spec, const TimeHistory& simulated,
                               const RecordFeatures& f, bool heldout) {
    const std::vector<std::vector<double>> s = conditionRecord(t, spec, simulated);
    const auto& m = heldout ? t.heldout : t.fit;
    const auto& mRms = heldout ? t.heldoutRms : t.fitRms;
    const RecordFeatures& mf = heldout ? t.heldoutFeatures : t.fitFeatures;
    RecordComparison out;
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
        const std::size_t K = t.samples.size();
        double se = 0, ms = 0, mm = 0, sm = 0, ss = 0, mmx = 0;
        for (std::size_t k = 0; k < K; ++k) {
            se += (s[c][k] - m[c][k]) * (s[c][k] - m[c][k]);
            ms += s[c][k];
            mm += m[c][k];
        }
        ms /= K;
        mm /= K;
        for (std::size_t k = 0; k < K; ++k) {
            sm += (s[c][k] - ms) * (m[c][k] - mm);
            ss += (s[c][k] - ms) * (s[c][k] - ms);
            mmx += (m[c][k] - mm) * (m[c][k] - mm);
        }
        const double rms = std::sqrt(se / K);
        out.rms_mps2.push_back(rms);
        out.correlation.push_back(ss > 0 && mmx > 0 ? sm / std::sqrt(ss * mmx) : 0.0);
        out.relativeMeanSquare += (rms / mRms[c]) * (rms / mRms[c]) / static_cast<double>(t.channels.size());
    }
    out.highBandRelativeRms = highBandRelativeRms(t.highBand, simulated, heldout);
    for (double x : out.highBandRelativeRms)
        out.highBandRelativeMeanSquare += x * x / static_cast<double>(out.highBandRelativeRms.size());
    out.features = f;
    out.pk1Error_pct = relativeError_pct(f.pk1_mps2, mf.pk1_mps2);
    out.pk2Error_pct = relativeError_pct(f.pk2_mps2, mf.pk2_mps2);
    out.pitchError_pct = f.linesFound && mf.linesFound ? relativeError_pct(f.pitch_hz, mf.pitch_hz) : NAN;
    out.bounceError_pct = f.linesFound && mf.linesFound ? relativeError_pct(f.bounce_hz, mf.bounce_hz) : NAN;
    out.patternMatches = f.linesFound && mf.linesFound && f.pitchAboveBounce() == mf.pitchAboveBounce();
    return out;
}

}  // namespace forkbench

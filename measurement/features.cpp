#include "measurement/features.h"

#include "common/errors.h"

#include <sstream>

namespace forkbench {

FeatureWindows calcFeatureWindows(const TestDefinition& test, double wheelbase_m, double recordEnd_s,
                                  const FeatureDefinition& definition) {
    if (!(wheelbase_m > 0)) {
        std::ostringstream msg;
        msg << "features: wheelbase " << wheelbase_m << " m must be positive";
        throw InputError(msg.str());
    }
    if (!(test.speed_kmh > 0)) {
        std::ostringstream msg;
        msg << "features: speed_kmh " << test.speed_kmh << " must be positive";
        throw InputError(msg.str());
    }
    FeatureWindows w;
    w.frontImpact_s = test.front_impact_time_s;
    w.rearImpact_s = w.frontImpact_s + wheelbase_m / test.speed_mps();
    w.pk1Begin_s = w.frontImpact_s;
    w.pk1End_s = w.rearImpact_s;
    w.pk2Begin_s = w.rearImpact_s + definition.pk2WindowBeginAfterRear_s;
    w.pk2End_s = w.rearImpact_s + definition.pk2WindowEndAfterRear_s;
    w.recordEnd_s = recordEnd_s;
    if (!(w.pk2Begin_s < w.pk2End_s)) {
        std::ostringstream msg;
        msg << "features: pk2 window [t_r + " << definition.pk2WindowBeginAfterRear_s << ", t_r + "
            << definition.pk2WindowEndAfterRear_s << "] s is empty";
        throw InputError(msg.str());
    }
    if (!(w.pk2End_s <= recordEnd_s)) {
        std::ostringstream msg;
        msg << "features: the pk2 window ends at " << w.pk2End_s << " s, after the record end "
            << recordEnd_s << " s (t_r = t_f + L / v = " << w.frontImpact_s << " + " << wheelbase_m
            << " m / " << test.speed_mps() << " m/s = " << w.rearImpact_s << " s)";
        throw InputError(msg.str());
    }
    return w;
}

SignalPeak findMaximum(const std::vector<double>& time_s, const std::vector<double>& values,
                       double begin_s, double end_s, bool includeEnd) {
    if (time_s.size() != values.size())
        throw InputError("findMaximum: " + std::to_string(time_s.size()) + " times but " +
                         std::to_string(values.size()) + " values");
    const double eps = time_s.size() > 1 ? 1e-6 * (time_s[1] - time_s[0]) : 0.0;
    bool found = false;
    SignalPeak peak;
    for (std::size_t k = 0; k < time_s.size(); ++k) {
        const double t = time_s[k];
        if (t < begin_s - eps) continue;
        if (includeEnd ? t > end_s + eps : t >= end_s - eps) break;
        if (!found || values[k] > peak.value_mps2) {
            peak = {values[k], t};
            found = true;
        }
    }
    if (!found) {
        std::ostringstream msg;
        msg << "findMaximum: no sample in [" << begin_s << ", " << end_s << (includeEnd ? "]" : ")") << " s";
        throw InputError(msg.str());
    }
    return peak;
}

PeakFeatures extractPeakFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m,
                                 const FeatureDefinition& definition) {
    if (history.sampleCount() < 2) throw InputError("features: the time history has fewer than two samples");
    PeakFeatures f;
    f.windows = calcFeatureWindows(test, wheelbase_m, history.time_s.back() + history.sampleStep(), definition);
    const Channel& reference = history.get(definition.peakChannel);
    f.pk1 = findMaximum(history.time_s, reference.values, f.windows.pk1Begin_s, f.windows.pk1End_s, false);
    f.pk2 = findMaximum(history.time_s, reference.values, f.windows.pk2Begin_s, f.windows.pk2End_s, true);
    f.freeFall = findFreeFallPlateaus(history.time_s, reference.values, definition.freeFall);
    return f;
}

SignalFeatures extractFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m,
                               const FeatureDefinition& definition) {
    SignalFeatures f;
    static_cast<PeakFeatures&>(f) = extractPeakFeatures(history, test, wheelbase_m, definition);
    f.pitch = identifyPitchAndBounce(history, f.windows.frontImpact_s,
                                     {f.windows.frontImpact_s, f.windows.rearImpact_s}, definition.pitch);
    return f;
}

SignalFeatures extractFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m) {
    return extractFeatures(history, test, wheelbase_m, featureDefinitionFor(test));
}

FeatureDefinition featureDefinitionFor(const TestDefinition& test) {
    FeatureDefinition d;
    d.peakChannel = test.reference_channel;
    d.pitch.front = TestDefinition::verticalChannels(test.front_sensors);
    d.pitch.rear = TestDefinition::verticalChannels(test.rear_sensors);
    return d;
}

}  // namespace forkbench

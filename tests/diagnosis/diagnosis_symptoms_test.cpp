// The residual symptoms against records built by hand on a 1 kHz, 4 s grid (front impact at
// 1 s, rear at 2 s, compared window [1, 3) s): every expected value is worked out from the
// symptom's definition (diagnosis_symptoms.h), not from the code.
#include "diagnosis/diagnosis_symptoms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using namespace forkbench;

namespace {

constexpr double kRate = 1000;
constexpr std::size_t kSamples = 4000;
const double kPi = std::acos(-1.0);
using Signal = std::function<double(double)>;

TimeHistory record(const Signal& fl, const Signal& ch) {
    TimeHistory h;
    Channel a{"FL_az", "m/s^2", {}}, b{"CH_az", "m/s^2", {}};
    for (std::size_t k = 0; k < kSamples; ++k) {
        const double t = static_cast<double>(k) / kRate;
        h.time_s.push_back(t);
        a.values.push_back(fl(t));
        b.values.push_back(ch(t));
    }
    h.channels = {a, b};
    return h;
}

const Signal kZero = [](double) { return 0.0; };

DiagnosisData data(const TimeHistory& measured) {
    DiagnosisData d;
    d.test.sample_rate_hz = kRate;
    d.windows.frontImpact_s = 1.0;
    d.windows.rearImpact_s = 2.0;
    d.channels = {"FL_az", "CH_az"};
    d.begin = 1000;
    d.end = 3000;
    d.average = measured;
    return d;
}

double value(const std::vector<Symptom>& symptoms, const std::string& name, const std::string& channel) {
    for (const Symptom& s : symptoms)
        if (s.name == name && s.channel == channel) return s.value;
    ADD_FAILURE() << "no symptom " << name << " on " << channel;
    return NAN;
}

int count(const std::vector<Symptom>& symptoms, const std::string& name, const std::string& channel) {
    int n = 0;
    for (const Symptom& s : symptoms) n += s.name == name && s.channel == channel;
    return n;
}

}  // namespace

TEST(DiagnosisSymptoms, ResidualRmsAndPeakErrorOfAScaledSine) {
    // Measured 2 sin(2 pi 5 t), model 1.5 times it. On [1, 3) s (ten whole periods) the
    // residual sin(2 pi 5 t) has RMS 1 / sqrt 2; the peaks (sampled at t = 0.05 + 0.2 k) are
    // 3 and 2, so the peak error is 1. CH_az is zero in both: no residual, no peak error.
    const TimeHistory m = record([](double t) { return 2.0 * std::sin(2 * kPi * 5 * t); }, kZero);
    const TimeHistory s = record([](double t) { return 3.0 * std::sin(2 * kPi * 5 * t); }, kZero);
    const std::vector<Symptom> out = analyseResiduals(data(m), s, {});
    EXPECT_NEAR(value(out, "residual_rms", "FL_az"), 1.0 / std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(value(out, "peak_error", "FL_az"), 1.0, 1e-9);
    EXPECT_NEAR(value(out, "residual_rms", "CH_az"), 0.0, 1e-12);
    EXPECT_NEAR(value(out, "peak_error", "CH_az"), 0.0, 1e-12);
    for (const Symptom& x : out) {
        if (x.name == "residual_rms" || x.name == "peak_error") {
            EXPECT_EQ(x.unit, "m/s^2");
        }
    }
    // The chassis is no hub: no free-fall symptoms on it, one pair on FL_az.
    EXPECT_EQ(count(out, "free_fall_measured_only", "CH_az"), 0);
    EXPECT_EQ(count(out, "free_fall_measured_only", "FL_az"), 1);
}

TEST(DiagnosisSymptoms, AMeasuredLineNoModeExplains) {
    // A 5 Hz line on the measured FL_az is the strongest of its spectrum; with no modes it is
    // unexplained, with a mode at 5.3 Hz (within 10 %) it is explained.
    const TimeHistory m = record([](double t) { return 2.0 * std::sin(2 * kPi * 5 * t); }, kZero);
    const std::vector<Symptom> lines = analyseResiduals(data(m), m, {});
    bool first = true;
    for (const Symptom& x : lines)
        if (x.name == "unexplained_spectral_line" && x.channel == "FL_az" && first) {
            EXPECT_NEAR(x.value, 5.0, 1e-9);
            EXPECT_EQ(x.unit, "Hz");
            first = false;
        }
    EXPECT_FALSE(first) << "no unexplained line on FL_az";
    Mode mode;
    mode.frequency_hz = 5.3;
    for (const Symptom& x : analyseResiduals(data(m), m, {mode})) {
        if (x.name == "unexplained_spectral_line" && x.channel == "FL_az") {
            EXPECT_FALSE(std::abs(x.value - 5.0) < 1.5) << x.value;
        }
    }
}

TEST(DiagnosisSymptoms, HighFrequencyBurstTheModelLacks) {
    // A 150 Hz sine of amplitude 1 on the measured CH_az from 1.9 to 2.3 s covers the 0.15 s
    // after the rear impact: its 40-300 Hz band there is the sine itself (RMS 1 / sqrt 2),
    // and the model has none. Nothing after the front impact.
    const TimeHistory m = record(kZero, [](double t) { return t >= 1.9 && t < 2.3 ? std::sin(2 * kPi * 150 * t) : 0.0; });
    const TimeHistory s = record(kZero, kZero);
    const std::vector<Symptom> out = analyseResiduals(data(m), s, {});
    EXPECT_NEAR(value(out, "hf_burst_excess_rear", "CH_az"), 1.0 / std::sqrt(2.0), 0.02);
    EXPECT_NEAR(value(out, "hf_burst_excess_front", "CH_az"), 0.0, 0.01);
    EXPECT_NEAR(value(out, "hf_burst_excess_rear", "FL_az"), 0.0, 1e-12);
    // The other way round the excess is negative: energy the model has and the truck not.
    EXPECT_NEAR(value(analyseResiduals(data(s), m, {}), "hf_burst_excess_rear", "CH_az"), -1.0 / std::sqrt(2.0), 0.02);
}

TEST(DiagnosisSymptoms, FreeFallSecondsInOneRecordAndNotTheOther) {
    // Measured FL_az at -g for 0.1 s (2.5 to 2.6 s); the model never: 0.1 s measured only.
    auto plateau = [](double from, double to) {
        return [from, to](double t) { return t >= from - 1e-9 && t < to - 1e-9 ? -9.81 : 0.0; };
    };
    const TimeHistory m = record(plateau(2.5, 2.6), kZero);
    const TimeHistory s = record(kZero, kZero);
    std::vector<Symptom> out = analyseResiduals(data(m), s, {});
    EXPECT_NEAR(value(out, "free_fall_measured_only", "FL_az"), 0.1, 1e-9);
    EXPECT_NEAR(value(out, "free_fall_model_only", "FL_az"), 0.0, 1e-12);
    // The model flies 2.5 to 2.6 s, the truck 2.55 to 2.6 s: 0.05 s the model only.
    out = analyseResiduals(data(record(plateau(2.55, 2.6), kZero)), record(plateau(2.5, 2.6), kZero), {});
    EXPECT_NEAR(value(out, "free_fall_measured_only", "FL_az"), 0.0, 1e-9);
    EXPECT_NEAR(value(out, "free_fall_model_only", "FL_az"), 0.05, 1e-9);
    for (const Symptom& x : out) {
        if (x.name.rfind("free_fall", 0) == 0) {
            EXPECT_EQ(x.unit, "s");
        }
    }
}

TEST(DiagnosisSymptoms, RunScatterAndTimingScatter) {
    // Three runs at 1, 2 and 3 everywhere: the sample standard deviation across them is 1 at
    // every sample. Offsets (-1, 0, 1) ms front and (2, -2, 0) ms rear: RMS sqrt(2/3) and
    // sqrt(8/3) ms.
    DiagnosisData d = data(record(kZero, kZero));
    for (int r = 1; r <= 3; ++r) {
        const double v = r;
        d.runs.push_back(record([v](double) { return v; }, [v](double) { return 2 * v; }));
    }
    d.runOffsets = {{-0.001, 0.002}, {0.0, -0.002}, {0.001, 0.0}};
    const std::vector<Symptom> out = runScatterSymptoms(d);
    EXPECT_NEAR(value(out, "run_to_run_std", "FL_az"), 1.0, 1e-9);
    EXPECT_NEAR(value(out, "run_to_run_std", "CH_az"), 2.0, 1e-9);
    EXPECT_NEAR(value(out, "front_impact_timing_std", "all"), std::sqrt(2.0 / 3.0), 1e-9);
    EXPECT_NEAR(value(out, "rear_impact_timing_std", "all"), std::sqrt(8.0 / 3.0), 1e-9);
    for (const Symptom& x : out) {
        if (x.name.find("timing") != std::string::npos) {
            EXPECT_EQ(x.unit, "ms");
        }
    }
}

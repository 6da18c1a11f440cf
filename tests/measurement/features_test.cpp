#include "measurement/feature_spectra.h"
#include "measurement/features.h"
#include "measurement/measured_dataset.h"
#include "common/errors.h"
#include "tests/support/synthetic_hubs.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

TestDefinition makeTest(double frontImpact_s = 0.75, double speed_kmh = 11.0, double record_s = 5.0) {
    TestDefinition t;
    t.sample_rate_hz = 2000;
    t.lowpass_hz = 400;
    t.speed_kmh = speed_kmh;
    t.front_impact_time_s = frontImpact_s;
    t.record_length_s = record_s;
    t.sensors = {"FL", "FR", "RL", "RR"};
    return t;
}

/// Adds a narrow Gaussian bump of height `value` at `time_s` to FL_az.
void addPeak(TimeHistory& h, double time_s, double value) {
    auto& fl = const_cast<Channel&>(h.get("FL_az"));
    for (std::size_t k = 0; k < h.sampleCount(); ++k) {
        const double d = (h.time_s[k] - time_s) / 0.004;
        fl.values[k] += value * std::exp(-0.5 * d * d);
    }
}

}  // namespace

TEST(FeatureWindows, DeriveFromFrontImpactWheelbaseAndSpeed) {
    const TestDefinition test = makeTest(0.6, 9.0);
    const FeatureWindows w = calcFeatureWindows(test, 2.0, 5.0);
    const double tr = 0.6 + 2.0 / (9.0 / 3.6);  // 1.4 s
    EXPECT_NEAR(w.rearImpact_s, tr, 1e-12);
    EXPECT_NEAR(w.pk1Begin_s, 0.6, 1e-12);
    EXPECT_NEAR(w.pk1End_s, tr, 1e-12);
    EXPECT_NEAR(w.pk2Begin_s, tr + 0.2, 1e-12);
    EXPECT_NEAR(w.pk2End_s, tr + 0.8, 1e-12);
}

TEST(FeatureWindows, Pk2WindowBeyondTheRecordIsRejectedQuotingTheRearImpact) {
    try {
        calcFeatureWindows(makeTest(0.75, 11.0, 2.0), 2.3, 2.0);
        FAIL() << "window beyond the record accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("t_r"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("2.3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(calcFeatureWindows(makeTest(), 0.0, 5.0), InputError);
}

TEST(Features, Pk1AndPk2ComeFromTheirWindowsAndIgnoreLargerDecoys) {
    const TestDefinition test = makeTest();
    const double wheelbase = 2.3, tr = 0.75 + 2.3 / (11.0 / 3.6);
    TimeHistory h = synthetic::makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}},
                                               {0.75, tr}, {1.0, 0.7}, 0.05);
    const TimeHistory background = h;
    auto backgroundAt = [&](double t) {
        return background.get("FL_az").values[static_cast<std::size_t>(std::lround(t * 2000))];
    };
    addPeak(h, 1.02, 20.0);       // pk1
    addPeak(h, 0.60, 40.0);       // decoy before t_f
    addPeak(h, tr + 0.1, 30.0);   // decoy between t_r and t_r + 0.2 (the front's ringing)
    addPeak(h, tr + 0.45, 12.0);  // pk2
    addPeak(h, tr + 1.2, 25.0);   // decoy after the pk2 window
    const SignalFeatures f = extractFeatures(h, test, wheelbase);
    // Each bump rides on the modal background, which moves little over its 4 ms width.
    EXPECT_NEAR(f.pk1.time_s, 1.02, 0.003);
    EXPECT_NEAR(f.pk1.value_mps2, 20.0 + backgroundAt(1.02), 0.3);
    EXPECT_NEAR(f.pk2.time_s, tr + 0.45, 0.003);
    EXPECT_NEAR(f.pk2.value_mps2, 12.0 + backgroundAt(tr + 0.45), 0.3);
    EXPECT_NEAR(f.pitch.pitch_hz, 3.8, 0.02);
}

TEST(Features, WindowEndsFollowTheContract) {
    // pk1 excludes t_r itself; pk2 includes t_r + 0.8.
    std::vector<double> t, v;
    for (int k = 0; k <= 100; ++k) {
        t.push_back(k * 0.01);
        v.push_back(0.0);
    }
    v[50] = 5.0;  // at 0.5 s
    EXPECT_DOUBLE_EQ(findMaximum(t, v, 0.2, 0.5, false).value_mps2, 0.0);
    EXPECT_DOUBLE_EQ(findMaximum(t, v, 0.2, 0.5, true).value_mps2, 5.0);
    EXPECT_DOUBLE_EQ(findMaximum(t, v, 0.5, 0.6, false).time_s, 0.5);
    EXPECT_THROW(findMaximum(t, v, 2.0, 3.0, true), InputError);
}

TEST(Features, BundledDatasetShowsTheStudysPattern) {
    const MeasuredDataset data = readMeasuredDataset(std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh");
    const double wheelbase = 2.300;  // docs/reference-figures.md: the truck
    const SignalFeatures f = extractFeatures(data.average, data.test, wheelbase);
    const FeatureWindows& w = f.windows;
    EXPECT_GE(f.pk1.time_s, w.frontImpact_s);
    EXPECT_LT(f.pk1.time_s, w.rearImpact_s);
    EXPECT_GE(f.pk2.time_s, w.pk2Begin_s);
    EXPECT_LE(f.pk2.time_s, w.pk2End_s);
    EXPECT_GT(f.pk1.value_mps2, f.pk2.value_mps2);
    EXPECT_GT(f.pk1.value_mps2, 9.81);  // the rebound exceeds 1 g
    // The pitch line is the front/rear antiphase one, in the band the study reports.
    EXPECT_GE(f.pitch.pitch_hz, 3.0);
    EXPECT_LE(f.pitch.pitch_hz, 4.5);
    EXPECT_GT(std::abs(f.pitch.pitch.frontRearPhase_deg), 90.0);
    EXPECT_LT(std::abs(f.pitch.bounce.frontRearPhase_deg), 90.0);
    EXPECT_LT(f.pitch.pitch.frontRearCorrelation, 0.0);
    EXPECT_GT(f.pitch.bounce.frontRearCorrelation, 0.0);
    EXPECT_TRUE(f.pitch.patternConsistent);
    EXPECT_GT(std::abs(f.pitch.pitch_hz - f.pitch.bounce_hz), 0.3);
    // Free flight of the front axle between the impact and the rear impact.
    ASSERT_FALSE(f.freeFall.empty());
    for (const auto& p : f.freeFall) {
        EXPECT_GT(p.begin_s, w.frontImpact_s);
        EXPECT_NEAR(p.mean_mps2, -9.81, 1.0);
    }
}

TEST(FeatureSpectra, ChannelPsdIntegratesToTheWindowsMeanSquare) {
    TimeHistory h = synthetic::makeSyntheticHubs({{50.0, 0.0, 2.0, 2.0, 0.0}}, {0.0}, {1.0}, 0.0, 1000, 4.0);
    const Psd psd = calcChannelPsd(h, "FL_az", 1.0, 3.0, 0.5);
    double sum = 0;
    for (double p : psd.density) sum += p * (psd.frequency_hz[1] - psd.frequency_hz[0]);
    EXPECT_NEAR(sum, 2.0, 0.02);  // A^2 / 2 with A = 2
    const Spectrogram sg = calcChannelSpectrogram(h, "FL_az", 0.5, 0.5);
    EXPECT_NEAR(sg.time_s.front(), 0.25, 1e-12);
    EXPECT_THROW(calcChannelPsd(h, "XX_az", 1.0, 3.0, 0.5), InputError);
}

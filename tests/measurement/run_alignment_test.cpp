// Run alignment on both impacts: runs made of two analytic transients, the rear one
// delayed by a known amount per run (the speed scatter), must come back with those delays
// (centred) and average into the undelayed transient, unsmeared.
#include "measurement/run_alignment.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

constexpr double kRate = 2000, kFront = 0.75, kRear = 1.55;
const double kPi = std::acos(-1.0);

/// A decaying sine starting at t0 (zero before), with a smooth onset over a few ms as the
/// rig's low-pass leaves an impact.
double transient(double t, double t0, double f_hz, double amplitude) {
    if (t < t0) return 0;
    const double s = t - t0;
    return amplitude * (1 - std::exp(-s * s / 1.6e-5)) * std::exp(-12.0 * s) * std::sin(2 * kPi * f_hz * s);
}

TimeHistory run(double frontDelay_s, double rearDelay_s) {
    TimeHistory h;
    Channel fl{"FL_az", "m/s^2", {}}, rl{"RL_az", "m/s^2", {}};
    for (int k = 0; k < 2 * static_cast<int>(kRate) + 1000; ++k) {
        const double t = k / kRate;
        h.time_s.push_back(t);
        const double front = transient(t, kFront + frontDelay_s, 18.0, 30.0);
        const double rear = transient(t, kRear + rearDelay_s, 35.0, 20.0);
        fl.values.push_back(front + 0.3 * rear);
        rl.values.push_back(0.3 * front + rear);
    }
    h.channels = {fl, rl};
    return h;
}

FeatureWindows windows() {
    FeatureWindows w;
    w.frontImpact_s = kFront;
    w.rearImpact_s = kRear;
    return w;
}

double peakAfter(const TimeHistory& h, const std::string& channel, double t0) {
    double peak = 0;
    for (std::size_t k = 0; k < h.sampleCount(); ++k)
        if (h.time_s[k] >= t0) peak = std::max(peak, std::abs(h.get(channel).values[k]));
    return peak;
}

}  // namespace

TEST(RunAlignment, RecoversEachRunsRearDelayCentred) {
    // Rear delays of a 1 % speed scatter on a 0.8 s wheelbase delay (up to 10 ms), front
    // within a sample, as the rig leaves them; none a whole number of samples.
    const std::vector<double> front = {0.0002, -0.0004, 0.0, 0.0003, -0.0001};
    const std::vector<double> rear = {0.0081, -0.0063, 0.0012, -0.0097, 0.0037};
    std::vector<TimeHistory> runs;
    for (std::size_t r = 0; r < rear.size(); ++r) runs.push_back(run(front[r], rear[r]));
    double meanFront = 0, meanRear = 0;
    for (std::size_t r = 0; r < rear.size(); ++r) {
        meanFront += front[r] / 5;
        meanRear += rear[r] / 5;
    }
    const AlignedRuns a = alignRunsOnImpacts(runs, windows());
    ASSERT_EQ(a.offsets.size(), rear.size());
    for (std::size_t r = 0; r < rear.size(); ++r) {
        EXPECT_NEAR(a.offsets[r].front_s, front[r] - meanFront, 5e-5) << "run " << r + 1;
        EXPECT_NEAR(a.offsets[r].rear_s, rear[r] - meanRear, 5e-5) << "run " << r + 1;
    }
    // The aligned average is the transient at the mean delay, not its smear: every sample
    // within 1 % of the peak, while the plain average loses much of the rear peak.
    std::vector<const TimeHistory*> plainRuns, alignedRuns;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        plainRuns.push_back(&runs[r]);
        alignedRuns.push_back(&a.runs[r]);
    }
    const TimeHistory plain = averageRuns(plainRuns), aligned = averageRuns(alignedRuns);
    const TimeHistory truth = run(meanFront, meanRear);
    double worst = 0;
    for (std::size_t k = 0; k < truth.sampleCount(); ++k)
        worst = std::max(worst, std::abs(aligned.get("RL_az").values[k] - truth.get("RL_az").values[k]));
    const double truePeak = peakAfter(truth, "RL_az", kRear - 0.05);
    EXPECT_LT(worst, 0.01 * truePeak);
    EXPECT_LT(peakAfter(plain, "RL_az", kRear - 0.05), 0.9 * truePeak);
}

TEST(RunAlignment, IdenticalRunsStayAsRecorded) {
    const std::vector<TimeHistory> runs(4, run(0.0, 0.0));
    const AlignedRuns a = alignRunsOnImpacts(runs, windows());
    for (std::size_t r = 0; r < runs.size(); ++r) {
        EXPECT_NEAR(a.offsets[r].front_s, 0.0, 1e-12);
        EXPECT_NEAR(a.offsets[r].rear_s, 0.0, 1e-12);
        for (std::size_t c = 0; c < runs[r].channels.size(); ++c)
            for (std::size_t k = 0; k < runs[r].sampleCount(); ++k)
                ASSERT_NEAR(a.runs[r].channels[c].values[k], runs[r].channels[c].values[k], 1e-12);
    }
}

TEST(RunAlignment, ShiftReadsTheRunLaterByTheOffset) {
    // A ramp read 2.5 samples later reads 2.5 samples more; cubic interpolation is exact on it.
    TimeHistory h;
    Channel c{"FL_az", "m/s^2", {}};
    for (int k = 0; k < 100; ++k) {
        h.time_s.push_back(k / kRate);
        c.values.push_back(k);
    }
    h.channels = {c};
    const TimeHistory s = shiftRun(h, {2.5 / kRate, -1.25 / kRate}, 0.02, 0.03);
    EXPECT_NEAR(s.channels[0].values[10], 12.5, 1e-12);   // before the blend: front offset
    EXPECT_NEAR(s.channels[0].values[80], 78.75, 1e-12);  // after it: rear offset
    EXPECT_NEAR(s.channels[0].values[50], 50 + 0.5 * (2.5 - 1.25), 1e-12);  // halfway: the mean
}

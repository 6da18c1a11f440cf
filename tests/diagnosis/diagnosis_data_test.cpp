// The diagnosis's data split (odd runs fitted, even runs held out), its residual measures and
// the effective sample count of the criterion.
#include "diagnosis/diagnosis_data.h"
#include "common/errors.h"
#include "common/test_definition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace forkbench;

namespace {

const std::string kDataset = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";

// Runs whose every sample equals the run number, on the bundled test's grid.
MeasuredDataset constantRuns(int count) {
    MeasuredDataset d;
    d.test = readTestDefinition(kDataset);
    const std::size_t n = d.test.sampleCount();
    TimeHistory h;
    for (std::size_t k = 0; k < n; ++k) h.time_s.push_back(static_cast<double>(k) / d.test.sample_rate_hz);
    for (const char* name : {"FL_az", "CH_az"}) h.add(name, "m/s^2").values.assign(n, 0.0);
    d.average = h;
    for (int r = 1; r <= count; ++r) {
        TimeHistory run = h;
        for (Channel& c : run.channels) c.values.assign(n, static_cast<double>(r));
        d.runs.push_back(run);
    }
    return d;
}

}  // namespace

TEST(DiagnosisData, OddRunsAreFittedEvenRunsHeldOut) {
    const DiagnosisData d = makeDiagnosisData(constantRuns(5), 1.5, 2.6, 0.8);
    EXPECT_EQ(d.fitRunCount, 3);
    ASSERT_EQ(d.heldoutRuns.size(), 2u);
    EXPECT_DOUBLE_EQ(d.fitAverage.get("FL_az").values[100], 3.0);      // (1 + 3 + 5) / 3
    EXPECT_DOUBLE_EQ(d.heldoutAverage.get("CH_az").values[100], 3.0);  // (2 + 4) / 2
    EXPECT_DOUBLE_EQ(d.heldoutRuns[1].get("FL_az").values[0], 4.0);
    EXPECT_DOUBLE_EQ(d.evalTest.record_length_s, 2.6);
    // The window opens 0.05 s before the front impact and stays inside the shortened record.
    EXPECT_NEAR(d.average.time_s[d.begin], d.windows.frontImpact_s - 0.05, 1e-9);
    EXPECT_LE(d.average.time_s[d.end - 1], 2.6 - 0.05 + 1e-9);
}

TEST(DiagnosisData, TheFullDiagnosisEvaluatesUpToTheWindowsEndAndTheFilterMargin) {
    const DiagnosisData d = makeDiagnosisData(constantRuns(3), 1.5, 0, 0.8);
    // The bundled test: t_r = t_f + wheelbase / speed; the window closes at t_r + 0.8 s and
    // the evaluated record 0.05 s later (at a sample), well before the 5 s record's end.
    const double tr = d.test.front_impact_time_s + 1.5 / (d.test.speed_kmh / 3.6);
    EXPECT_NEAR(d.windows.rearImpact_s, tr, 1e-9);
    EXPECT_NEAR(d.evalTest.record_length_s, tr + 0.85, 1.0 / d.test.sample_rate_hz);
    EXPECT_GE(d.evalTest.record_length_s, tr + 0.85 - 1e-9);
    EXPECT_DOUBLE_EQ(d.test.record_length_s, 5.0);  // the assessment's record stays whole
    EXPECT_NEAR(d.average.time_s[d.end], tr + 0.8, 1.0 / d.test.sample_rate_hz);
    EXPECT_EQ(d.split.samples, d.evalTest.sampleCount());
}

TEST(DiagnosisData, OneRunLeavesNothingToHoldOut) {
    try {
        makeDiagnosisData(constantRuns(1), 1.5, 0, 0.8);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("at least two"), std::string::npos) << e.what();
    }
}

TEST(DiagnosisData, ResidualsInMetresPerSecondSquared) {
    const DiagnosisData d = makeDiagnosisData(constantRuns(4), 1.5, 0, 0.8);
    TimeHistory sim = d.heldoutAverage;  // 3 everywhere
    sim.get("FL_az");
    for (double& v : sim.channels[0].values) v += 2.0;  // FL_az off by 2, CH_az exact
    const std::vector<double> rms = channelRmsResidual(d, sim, d.heldoutAverage);
    EXPECT_NEAR(rms[0], 2.0, 1e-12);
    EXPECT_NEAR(rms[1], 0.0, 1e-12);
    // The fits' band-split measure: a constant offset is all low band, no high-band energy.
    EXPECT_NEAR(bandResidualMeanSquare(d, modelBands(d, sim), d.heldoutBands), 2.0, 1e-12);  // (4 + 0) / 2
    TimeHistory shortSim = sim;
    for (Channel& c : shortSim.channels) c.values.resize(d.end - 1);
    shortSim.time_s.resize(d.end - 1);
    EXPECT_THROW(channelRmsResidual(d, shortSim, d.heldoutAverage), ComputationError);
    EXPECT_THROW(modelBands(d, shortSim), ComputationError);
}

TEST(DiagnosisData, EffectiveSamplesCountCorrelatedResidualsOnce) {
    const DiagnosisData d = makeDiagnosisData(constantRuns(2), 1.5, 0, 0.8);
    const double n = static_cast<double>(d.end - d.begin);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    TimeHistory white = d.average, smooth = d.average;
    for (Channel& c : white.channels)
        for (double& v : c.values) v = g(rng);
    // A moving average over 20 samples: about 20 times fewer independent samples.
    for (std::size_t c = 0; c < smooth.channels.size(); ++c) {
        const auto& w = white.channels[c].values;
        auto& s = smooth.channels[c].values;
        for (std::size_t k = 0; k < s.size(); ++k) {
            double sum = 0;
            for (std::size_t j = 0; j < 20; ++j) sum += w[(k + j) % w.size()];
            s[k] = sum / 20;
        }
    }
    const double nWhite = effectiveSampleCount(d, white, d.average);
    const double nSmooth = effectiveSampleCount(d, smooth, d.average);
    EXPECT_GT(nWhite, 1.5 * n);   // two channels, close to n each
    EXPECT_LE(nWhite, 2.0 * n);
    EXPECT_LT(nSmooth, nWhite / 8);
    EXPECT_GT(nSmooth, nWhite / 40);
}

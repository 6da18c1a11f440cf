// The record objective's residuals against hand-made records: the measured fit half itself,
// the same scaled, and features moved by a known fraction of their tolerance.
#include "calibration/record_objective.h"
#include "common/errors.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_split.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

const std::string kDataset = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";
constexpr double kWheelbase_m = 2.3;

struct RecordObjective : testing::Test {
    static MeasuredDataset* dataset;
    static RunSplit* split;
    static RecordTargets* targets;
    static void SetUpTestSuite() {
        dataset = new MeasuredDataset(readMeasuredDataset(kDataset));
        const FeatureWindows w = calcFeatureWindows(dataset->test, kWheelbase_m, dataset->test.record_length_s);
        split = new RunSplit(splitRunsOddEven(*dataset, w, "the test"));
        targets = new RecordTargets(makeRecordTargets(*dataset, *split, kWheelbase_m, RecordObjectiveSpec{}));
    }
    static void TearDownTestSuite() {
        delete targets;
        delete split;
        delete dataset;
    }
};
MeasuredDataset* RecordObjective::dataset = nullptr;
RunSplit* RecordObjective::split = nullptr;
RecordTargets* RecordObjective::targets = nullptr;

double sumSquares(const std::vector<double>& r, std::size_t begin, std::size_t end) {
    double s = 0;
    for (std::size_t i = begin; i < end; ++i) s += r[i] * r[i];
    return s;
}

}  // namespace

TEST_F(RecordObjective, WindowAndSamplingFollowTheSpec) {
    const RecordObjectiveSpec spec;
    const RecordTargets& t = *targets;
    // [t_f - 0.05, t_r + 0.8] every 5 ms at 2 kHz: every 10th sample.
    const double tr = 0.75 + 2.3 / (11.0 / 3.6);
    EXPECT_NEAR(t.window_begin_s, 0.70, 1e-9);
    EXPECT_NEAR(t.window_end_s, tr + 0.8, 1e-9);
    EXPECT_EQ(t.samples[1] - t.samples[0], 10u);
    EXPECT_EQ(t.samples.size(), static_cast<std::size_t>(std::floor((t.window_end_s - t.window_begin_s) / 0.005 + 1e-9)) + 1);
    EXPECT_EQ(recordResidualCount(t), 3 * t.samples.size() + 4);
    EXPECT_EQ(t.noise.size(), recordResidualCount(t));
    EXPECT_EQ(t.fitRuns, 8);
    // The default feature weight: one independent sample of the record, 2 x 12 Hz x T x 3 channels.
    const double T = (tr + 0.8) - 0.70;
    EXPECT_NEAR(t.featureWeight, 1.0 / std::sqrt(2.0 * 12.0 * T * 3.0), 1e-12);
    EXPECT_EQ(t.heldoutRuns, 7);
    (void)spec;
}

TEST_F(RecordObjective, TheFitHalfItselfLeavesOnlyTheFeatureResiduals) {
    const RecordObjectiveSpec spec;
    const std::vector<double> r = recordResiduals(*targets, spec, split->fitAverage, targets->fitFeatures);
    EXPECT_LT(sumSquares(r, 0, r.size()), 1e-20);
}

TEST_F(RecordObjective, ARecordTenPerCentTooLargeCostsTheSquaredRelativeError) {
    // Every channel scaled by 1.1: each channel's relative RMS error is 0.1, so the record
    // block's sum of squares is the mean over channels of 0.1^2 = 0.01 (weight 1).
    const RecordObjectiveSpec spec;
    TimeHistory scaled = split->fitAverage;
    for (Channel& c : scaled.channels)
        for (double& x : c.values) x *= 1.1;
    const std::vector<double> r = recordResiduals(*targets, spec, scaled, targets->fitFeatures);
    const std::size_t record = 3 * targets->samples.size();
    EXPECT_NEAR(sumSquares(r, 0, record), 0.01, 1e-9);
}

TEST_F(RecordObjective, AFeatureAtItsToleranceWeighsLnTwoAndFarOutsideOnlyLogarithmically) {
    const RecordObjectiveSpec spec;
    RecordFeatures f = targets->fitFeatures;
    f.pk1_mps2 *= 1.03;     // +3 %: its tolerance
    f.pitch_hz *= 0.995;    // -0.5 %: half its 1 % tolerance
    const std::vector<double> r = recordResiduals(*targets, spec, split->fitAverage, f);
    const std::size_t record = 3 * targets->samples.size();
    // The Cauchy loss: (r / w_f)^2 = ln(1 + e^2) for e tolerances off.
    const double w = targets->featureWeight;
    EXPECT_NEAR(r[record + 0] * r[record + 0], w * w * std::log(2.0), 1e-12);
    EXPECT_NEAR(r[record + 1], 0.0, 1e-12);
    EXPECT_NEAR(r[record + 2], -w * std::sqrt(std::log(1.25)), 1e-12);
    EXPECT_NEAR(r[record + 3], 0.0, 1e-12);
    // Thirty tolerances off costs ln(901) = 6.8, not 900.
    f = targets->fitFeatures;
    f.pitch_hz *= 1.30;
    const std::vector<double> far = recordResiduals(*targets, spec, split->fitAverage, f);
    EXPECT_NEAR(far[record + 2] * far[record + 2], w * w * std::log(901.0), 1e-9);
}

TEST_F(RecordObjective, TheMeasuredLinesHaveThePitchAboveTheBounce) {
    // The bundled truck's band-pass mode phases: antiphase line above the in-phase one.
    EXPECT_TRUE(targets->fitFeatures.linesFound);
    EXPECT_TRUE(targets->fitFeatures.pitchAboveBounce());
    EXPECT_TRUE(targets->heldoutFeatures.pitchAboveBounce());
}

TEST_F(RecordObjective, ComparisonOfTheHeldoutHalfWithItselfIsPerfect) {
    const RecordObjectiveSpec spec;
    const RecordComparison c = compareRecord(*targets, spec, split->heldoutAverage, targets->heldoutFeatures, true);
    for (std::size_t k = 0; k < c.rms_mps2.size(); ++k) {
        EXPECT_LT(c.rms_mps2[k], 1e-12);
        EXPECT_NEAR(c.correlation[k], 1.0, 1e-12);
    }
    EXPECT_TRUE(c.patternMatches);
}

TEST_F(RecordObjective, ARecordShorterThanTheWindowIsAComputationError) {
    TimeHistory shorter = split->fitAverage;
    shorter.time_s.resize(100);
    for (Channel& c : shorter.channels) c.values.resize(100);
    EXPECT_THROW(recordResiduals(*targets, RecordObjectiveSpec{}, shorter, targets->fitFeatures), ComputationError);
}

TEST_F(RecordObjective, AConstantMisfitCountsOncePerChannelInTheUncertainty) {
    // A channel's residual constant at c is correlated over the whole block (L = K by hand:
    // 1 + 2 sum_{lag=1}^{K-1} (K - lag) / K = K), so its uncertainty is |c| sqrt(K), far above
    // the scatter; a feature's is the larger of its scatter and its misfit.
    const std::size_t K = targets->samples.size();
    std::vector<double> r(recordResidualCount(*targets), 0.0);
    for (std::size_t k = 0; k < K; ++k) r[k] = 0.01;
    r[3 * K + 1] = 2.0;  // pk2 misfit
    const std::vector<double> sigma = recordUncertainty(*targets, r);
    EXPECT_NEAR(sigma[0], 0.01 * std::sqrt(static_cast<double>(K)), 1e-9);
    EXPECT_NEAR(sigma[K - 1], 0.01 * std::sqrt(static_cast<double>(K)), 1e-9);
    EXPECT_EQ(sigma[K], targets->noise[K]);  // RL_az: no misfit, its scatter
    EXPECT_EQ(sigma[3 * K + 1], 2.0);
    EXPECT_EQ(sigma[3 * K], targets->noise[3 * K]);
}

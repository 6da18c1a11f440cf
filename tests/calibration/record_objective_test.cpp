// The record objective's residuals against hand-made records: the measured fit half itself,
// the same scaled, and features moved by a known fraction of their tolerance.
#include "calibration/heldout_record.h"
#include "calibration/record_objective.h"
#include "common/errors.h"
#include "loads/butterworth.h"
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

/// Where the high band's block starts and the features' starts.
std::size_t highBandBegin(const RecordTargets& t) { return t.channels.size() * t.samples.size(); }
std::size_t featuresBegin(const RecordTargets& t) { return recordResidualCount(t) - 4; }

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
    // The high band: octaves from 40 Hz while an edge is at most half the rig's 400 Hz
    // low-pass (40-80, 80-160, 160-400 Hz), every 10 ms on the same window.
    ASSERT_EQ(highBandEdges(t.highBand.split), (std::vector<double>{40, 80, 160}));
    EXPECT_EQ(t.highBand.samples.front(), t.samples.front());
    EXPECT_EQ(t.highBand.samples[1] - t.highBand.samples[0], 20u);
    EXPECT_EQ(t.highBand.channels, t.channels);
    EXPECT_EQ(recordResidualCount(t), 3 * t.samples.size() + 3 * 3 * t.highBand.samples.size() + 4);
    // With the fore-aft channels: the record's, then the same sensors' _ax, each scaled by
    // its sensor's record channel.
    RecordObjectiveSpec foreAft;
    foreAft.highBandForeAft = true;
    const RecordTargets f = makeRecordTargets(*dataset, *split, kWheelbase_m, foreAft);
    EXPECT_EQ(f.highBand.channels, (std::vector<std::string>{"FL_az", "RL_az", "CH_az", "FL_ax", "RL_ax", "CH_ax"}));
    EXPECT_EQ(f.highBand.scaleChannel, (std::vector<std::size_t>{0, 1, 2, 0, 1, 2}));
    EXPECT_EQ(recordResidualCount(f), 3 * f.samples.size() + 6 * 3 * f.highBand.samples.size() + 4);
    EXPECT_EQ(f.noise.size(), recordResidualCount(f));
    EXPECT_EQ(t.noise.size(), recordResidualCount(t));
    EXPECT_EQ(t.fitRuns, 8);
    // The default feature weight: one independent sample of the record, 2 x 12 Hz x T x 3 channels.
    const double T = (tr + 0.8) - 0.70;
    EXPECT_NEAR(t.featureWeight, 1.0 / std::sqrt(2.0 * 12.0 * T * 3.0), 1e-12);
    EXPECT_EQ(t.heldoutRuns, 7);
    (void)spec;
}

TEST_F(RecordObjective, TheFitHalfsAverageMatchesTheRecordButRingsLessThanItsRuns) {
    // The low band and the features of the odd runs' average are the targets themselves.
    // Its high band is not: the runs' ringing falls a little apart, so their average
    // cancels part of it, and the envelope of the average lies below the runs' mean energy.
    const RecordObjectiveSpec spec;
    const RecordTargets& t = *targets;
    const std::vector<double> r = recordResiduals(t, spec, split->fitAverage, t.fitFeatures);
    EXPECT_LT(sumSquares(r, 0, highBandBegin(t)), 1e-20);
    EXPECT_LT(sumSquares(r, featuresBegin(t), r.size()), 1e-20);
    double sum = 0;
    for (std::size_t i = highBandBegin(t); i < featuresBegin(t); ++i) sum += r[i];
    EXPECT_LT(sum, 0.0);
}

TEST_F(RecordObjective, ARecordTenPerCentTooLargeRingsTenPerCentTooMuch) {
    // Odd runs all the same run R: their mean energy is R's, so R itself leaves no high-band
    // residual. The envelope is sqrt(power - noise floor), both of which scale with the
    // square: R scaled by 1.1 is 10 % off in every band of every channel, so the high band's
    // block sums to the mean over the channels of (0.1 E_c / rms_c)^2, E_c the channel's
    // high-band envelope RMS and rms_c its record RMS (weight 1), the record's to 0.1^2.
    const RecordObjectiveSpec spec;
    const TimeHistory& R = *split->odd.front();
    RunSplit same;
    same.runs.assign(split->odd.size(), R);
    for (const TimeHistory& run : same.runs) same.odd.push_back(&run);
    same.even = split->even;
    same.fitAverage = R;
    same.heldoutAverage = split->heldoutAverage;
    const RecordTargets t = makeRecordTargets(*dataset, same, kWheelbase_m, spec);
    TimeHistory scaled = R;
    for (Channel& c : scaled.channels)
        for (double& x : c.values) x *= 1.1;
    const std::vector<double> exact = recordResiduals(t, spec, R, t.fitFeatures);
    EXPECT_LT(sumSquares(exact, highBandBegin(t), featuresBegin(t)), 1e-20);
    const std::vector<double> r = recordResiduals(t, spec, scaled, t.fitFeatures);
    double expected = 0;
    for (std::size_t c = 0; c < t.highBand.channels.size(); ++c)
        expected += std::pow(0.1 * t.highBand.fitRms[c] / t.fitRms[t.highBand.scaleChannel[c]], 2) / 3.0;
    EXPECT_NEAR(sumSquares(r, highBandBegin(t), featuresBegin(t)), expected, 1e-9 * expected);
    EXPECT_LT(expected, 1e-3 * 0.01);  // the ringing is a small part of the record
    EXPECT_NEAR(sumSquares(r, 0, highBandBegin(t)), 0.01, 1e-9);
    const RecordComparison c = compareRecord(t, spec, scaled, t.fitFeatures, false);
    for (double x : c.highBandRelativeRms) EXPECT_NEAR(x, 0.1, 1e-9);
    // A record without any ringing (R low-passed at 20 Hz, an octave below the high band)
    // is wholly wrong there: relative error 1, less the filter's leak into 40 Hz and above.
    TimeHistory quiet = R;
    for (Channel& ch : quiet.channels) ch.values = lowpassZeroPhase(ch.values, 1.0 / R.sampleStep(), 20.0, 4);
    for (double x : compareRecord(t, spec, quiet, t.fitFeatures, false).highBandRelativeRms) {
        EXPECT_GT(x, 0.97);
        EXPECT_LE(x, 1.0);
    }
}

TEST_F(RecordObjective, AFeatureAtItsToleranceWeighsLnTwoAndFarOutsideOnlyLogarithmically) {
    const RecordObjectiveSpec spec;
    RecordFeatures f = targets->fitFeatures;
    f.pk1_mps2 *= 1.03;     // +3 %: its tolerance
    f.pitch_hz *= 0.995;    // -0.5 %: half its 1 % tolerance
    const std::vector<double> r = recordResiduals(*targets, spec, split->fitAverage, f);
    const std::size_t record = featuresBegin(*targets);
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
    const std::size_t F = featuresBegin(*targets);
    r[F + 1] = 2.0;  // pk2 misfit
    // The first high-band block (FL_az, 40-80 Hz) as a channel of its own.
    const std::size_t H = highBandBegin(*targets), Kh = targets->highBand.samples.size();
    for (std::size_t k = 0; k < Kh; ++k) r[H + k] = 0.02;
    const std::vector<double> sigma = recordUncertainty(*targets, r);
    EXPECT_NEAR(sigma[0], 0.01 * std::sqrt(static_cast<double>(K)), 1e-9);
    EXPECT_NEAR(sigma[K - 1], 0.01 * std::sqrt(static_cast<double>(K)), 1e-9);
    EXPECT_EQ(sigma[K], targets->noise[K]);  // RL_az: no misfit, its scatter
    EXPECT_NEAR(sigma[H + Kh - 1], 0.02 * std::sqrt(static_cast<double>(Kh)), 1e-9);
    EXPECT_EQ(sigma[H + Kh], targets->noise[H + Kh]);  // the next band: its scatter
    EXPECT_EQ(sigma[F + 1], 2.0);
    EXPECT_EQ(sigma[F], targets->noise[F]);
}

TEST_F(RecordObjective, ACalibrationThatRingsMoreOnOneChannelIsWorseOnHeldOutData) {
    // Two models with the same low-passed record (the held-out average itself); the
    // "calibrated" one adds a 120 Hz burst on CH_az at the rear impact, far above the 12 Hz
    // record and inside the high band. Its record is as good, its chassis rings more: the
    // held-out check must call it worse and name the channel's high band.
    const RecordObjectiveSpec spec;
    const TimeHistory& initial = split->heldoutAverage;
    TimeHistory ringing = initial;
    const double tr = targets->windows.rearImpact_s;
    for (Channel& ch : ringing.channels)
        if (ch.name == "CH_az")
            for (std::size_t k = 0; k < ringing.sampleCount(); ++k) {
                const double t = ringing.time_s[k] - tr;
                if (t > 0) ch.values[k] += 2.0 * std::exp(-t / 0.05) * std::sin(2 * M_PI * 120.0 * t);
            }
    const HeldoutRecordCheck c = checkHeldoutRecord(*targets, spec, initial, targets->heldoutFeatures, ringing,
                                                    targets->heldoutFeatures);
    EXPECT_TRUE(c.worse) << c.verdict;
    EXPECT_NE(c.verdict.find("CH_az high band"), std::string::npos) << c.verdict;
    EXPECT_EQ(c.verdict.find("FL_az high band"), std::string::npos) << c.verdict;
    EXPECT_LT(c.heldoutCalibrated.rms_mps2[2], 0.05);  // the record itself is (nearly) untouched
}

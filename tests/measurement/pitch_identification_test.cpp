#include "measurement/pitch_identification.h"
#include "common/errors.h"
#include "tests/support/synthetic_hubs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

using namespace forkbench;
using forkbench::synthetic::SyntheticMode;
using forkbench::synthetic::makeSyntheticHubs;

namespace {
const double tf = 0.75, tr = 1.5;
}

TEST(PitchIdentification, AntiphaseLineIsPitchAndInPhaseLineIsBounce) {
    // 3.0 Hz: fronts and rears in phase (bounce); 3.8 Hz: fronts vs rears in antiphase (pitch).
    const TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}},
                                            {tf, tr}, {1.0, 0.7}, 0.3);
    const PitchIdentification p = identifyPitchAndBounce(h, tf, {tf, tr});
    EXPECT_NEAR(p.pitch_hz, 3.80, 0.01);
    EXPECT_NEAR(p.bounce_hz, 3.00, 0.01);
    EXPECT_NEAR(std::abs(p.pitch.frontRearPhase_deg), 180.0, 5.0);
    EXPECT_NEAR(p.bounce.frontRearPhase_deg, 0.0, 5.0);
    EXPECT_NEAR(p.pitch.frontPairPhase_deg, 0.0, 5.0);
    EXPECT_NEAR(p.bounce.rearPairPhase_deg, 0.0, 5.0);
    EXPECT_LT(p.pitch.frontRearCorrelation, -0.8);
    EXPECT_GT(p.bounce.frontRearCorrelation, 0.8);
    EXPECT_GT(p.pitch.modalConsistency, 0.95);
    EXPECT_TRUE(p.patternConsistent);
    EXPECT_NEAR(p.pitch.decayRate_1ps, 0.5, 0.05);
    EXPECT_NEAR(p.bounce.decayRate_1ps, 0.9, 0.05);
    // The spectral seeds are coarser than the fit; both must sit near the lines.
    EXPECT_NEAR(p.pitch.spectralPeak_hz, 3.8, 0.1);
    EXPECT_NEAR(p.bounce.spectralPeak_hz, 3.0, 0.1);
    EXPECT_GT(p.fitExplainedFraction, 0.9);
}

TEST(PitchIdentification, SwappedPhasesSwapTheLabels) {
    const TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, -4.0, 0.3}, {3.8, 0.5, 5.0, 3.0, 1.1}},
                                            {tf, tr}, {1.0, 0.7}, 0.3);
    const PitchIdentification p = identifyPitchAndBounce(h, tf, {tf, tr});
    EXPECT_NEAR(p.pitch_hz, 3.00, 0.01);
    EXPECT_NEAR(p.bounce_hz, 3.80, 0.01);
    EXPECT_NEAR(std::abs(p.pitch.frontRearPhase_deg), 180.0, 5.0);
    EXPECT_TRUE(p.patternConsistent);
}

TEST(PitchIdentification, LinesAreFoundAnywhereInTheSearchBandNotInAFixedOne) {
    const TimeHistory h = makeSyntheticHubs({{1.7, 0.4, 3.0, 3.0, 0.0}, {6.3, 0.8, 4.0, -2.0, 0.5}},
                                            {tf}, {1.0}, 0.2);
    const PitchIdentification p = identifyPitchAndBounce(h, tf, {tf});
    EXPECT_NEAR(p.pitch_hz, 6.30, 0.01);
    EXPECT_NEAR(p.bounce_hz, 1.70, 0.01);
}

TEST(PitchIdentification, OutOfBandContentAndOffsetsDoNotMoveTheLines) {
    TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}, {17.0, 2.0, 6.0, 6.0, 0.0}},
                                      {tf, tr}, {1.0, 0.7}, 0.3);
    for (auto& c : h.channels)
        for (double& v : c.values) v += 0.8;
    const PitchIdentification p = identifyPitchAndBounce(h, tf, {tf, tr});
    EXPECT_NEAR(p.pitch_hz, 3.80, 0.01);
    EXPECT_NEAR(p.bounce_hz, 3.00, 0.01);
}

TEST(PitchIdentification, OneLineOnlyIsAComputationError) {
    const TimeHistory h = makeSyntheticHubs({{3.8, 0.5, 5.0, -3.0, 0.0}}, {tf}, {1.0}, 0.0);
    EXPECT_THROW(identifyPitchAndBounce(h, tf, {tf}), ComputationError);
}

TEST(PitchIdentification, MissingHubOrStartOutsideTheRecordIsAnInputError) {
    TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}}, {tf}, {1.0}, 0.1);
    EXPECT_THROW(identifyPitchAndBounce(h, 6.0, {tf}), InputError);
    h.channels.pop_back();  // RR_az
    try {
        identifyPitchAndBounce(h, tf, {tf});
        FAIL() << "missing RR_az accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("RR_az"), std::string::npos) << e.what();
    }
}

TEST(PitchIdentification, ConcurrentCallsGiveTheSerialResultBitForBit) {
    // Calibration evaluates on threads; FFTW plans are shared and must not perturb results.
    const TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}},
                                            {tf, tr}, {1.0, 0.7}, 0.3);
    const PitchIdentification serial = identifyPitchAndBounce(h, tf, {tf, tr});
    std::vector<PitchIdentification> results(4);
    std::vector<std::thread> threads;
    for (auto& r : results) threads.emplace_back([&h, &r] { r = identifyPitchAndBounce(h, tf, {tf, tr}); });
    for (auto& t : threads) t.join();
    for (const auto& r : results) {
        EXPECT_EQ(r.pitch_hz, serial.pitch_hz);
        EXPECT_EQ(r.bounce_hz, serial.bounce_hz);
        EXPECT_EQ(r.pitch.frontRearPhase_deg, serial.pitch.frontRearPhase_deg);
    }
}

TEST(PitchIdentification, AnAxleWithOneSensorIsThatSensorAlone) {
    // Without noise RL = RR, so their mean is either of them: the three-sensor layout of a
    // three-wheeler (one rear sensor) must give what the four-sensor one gives, but for the
    // damped-sine fit's weighting (four channels count the rear twice).
    const TimeHistory four = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}},
                                               {tf, tr}, {1.0, 0.7}, 0.0);
    TimeHistory three;
    three.time_s = four.time_s;
    three.add("FL_az", "m/s^2").values = four.get("FL_az").values;
    three.add("FR_az", "m/s^2").values = four.get("FR_az").values;
    three.add("R_az", "m/s^2").values = four.get("RL_az").values;
    PitchIdentificationOptions one;
    one.rear = {"R_az"};
    const PitchIdentification a = identifyPitchAndBounce(four, tf, {tf, tr});
    const PitchIdentification b = identifyPitchAndBounce(three, tf, {tf, tr}, one);
    EXPECT_NEAR(b.pitch_hz, 3.80, 0.01);
    EXPECT_NEAR(b.bounce_hz, 3.00, 0.01);
    EXPECT_NEAR(b.pitch_hz, a.pitch_hz, 1e-4);
    EXPECT_NEAR(b.bounce_hz, a.bounce_hz, 1e-4);
    EXPECT_NEAR(b.pitch.frontRearPhase_deg, a.pitch.frontRearPhase_deg, 0.05);
    EXPECT_EQ(b.pitch.rearPairPhase_deg, 0.0);
    EXPECT_TRUE(b.patternConsistent);
}

TEST(PitchIdentification, AnAxleWithoutSensorsOrWithThreeIsAnInputError) {
    const TimeHistory h = makeSyntheticHubs({{3.0, 0.9, 2.0, 4.0, 0.3}, {3.8, 0.5, 5.0, -3.0, 1.1}}, {tf}, {1.0}, 0.0);
    PitchIdentificationOptions none;
    none.rear = {};
    EXPECT_THROW(identifyPitchAndBounce(h, tf, {tf}, none), InputError);
    PitchIdentificationOptions three;
    three.front = {"FL_az", "FR_az", "RL_az"};
    EXPECT_THROW(identifyPitchAndBounce(h, tf, {tf}, three), InputError);
}

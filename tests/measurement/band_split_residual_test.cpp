// The band-split residual: the low band compared sample by sample, each octave
// of the high band by its energy envelope, against records built from known signals.
#include "measurement/band_split_residual.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace forkbench;

namespace {

constexpr double kRate = 2000;
constexpr std::size_t kSamples = 4000;
const double kPi = std::acos(-1.0);

TimeHistory record(const std::function<double(double)>& signal) {
    TimeHistory h;
    Channel c{"RL_az", "m/s^2", {}};
    for (std::size_t k = 0; k < kSamples; ++k) {
        const double t = static_cast<double>(k) / kRate;
        h.time_s.push_back(t);
        c.values.push_back(signal(t));
    }
    h.channels = {c};
    return h;
}

/// A 150 Hz knock of 20 ms under a Hann window, centred at t0.
double knock(double t, double t0, double amplitude) {
    const double s = t - t0;
    if (std::abs(s) > 0.01) return 0;
    return amplitude * 0.5 * (1 + std::cos(kPi * s / 0.01)) * std::sin(2 * kPi * 150 * s);
}

/// One high band (no top frequency given).
BandSplitSettings settings() {
    BandSplitSettings s;
    s.quietBegin_s = 0.05;
    s.quietEnd_s = 0.5;
    return s;
}

/// Octaves from 40 Hz up to a 400 Hz rig filter: 40-80, 80-160, 160-400 Hz.
BandSplitSettings octaveSettings() {
    BandSplitSettings s = settings();
    s.top_hz = 400;
    return s;
}

/// A burst of `hz` and amplitude a between 1.0 and 1.2 s (10 ms Hann ramps), else zero.
double burst(double t, double hz, double a) {
    const double ramp = 0.01;
    if (t < 1.0 || t > 1.2) return 0;
    const double edge = std::min(t - 1.0, 1.2 - t);
    const double w = edge < ramp ? 0.5 * (1 - std::cos(kPi * edge / ramp)) : 1.0;
    return a * w * std::sin(2 * kPi * hz * t);
}

double timeDomainRms(const TimeHistory& a, const TimeHistory& b, std::size_t begin, std::size_t end) {
    double sum = 0;
    for (std::size_t k = begin; k < end; ++k) {
        const double d = a.channels[0].values[k] - b.channels[0].values[k];
        sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(end - begin));
}

}  // namespace

TEST(BandSplitResidual, LowBandPassesSampleBySample) {
    // A 3 Hz pitch-like oscillation is all low band: the model equal to it has zero residual,
    // one of 1.1 times its amplitude the time-domain difference (0.1 x amplitude / sqrt 2).
    const TimeHistory m = record([](double t) { return 4.0 * std::sin(2 * kPi * 3 * t); });
    const TimeHistory s = record([](double t) { return 4.4 * std::sin(2 * kPi * 3 * t); });
    const BandSplit bm = splitBands({&m}, settings()), bs = splitBands({&s}, settings());
    EXPECT_NEAR(bandSplitChannelRms(bm, bm, {"RL_az"}, 1000, 3000)[0], 0.0, 1e-12);
    EXPECT_NEAR(bandSplitChannelRms(bs, bm, {"RL_az"}, 1000, 3000)[0], 0.4 / std::sqrt(2.0), 0.004);
}

TEST(BandSplitResidual, HighBandEdgesAreOctavesUpToTheRigFilter) {
    EXPECT_EQ(highBandEdges(settings()), std::vector<double>({40}));
    EXPECT_EQ(highBandEdges(octaveSettings()), std::vector<double>({40, 80, 160}));
    BandSplitSettings s = settings();
    s.top_hz = 159;  // the second band would be narrower than an octave
    EXPECT_EQ(highBandEdges(s), std::vector<double>({40}));
    s.top_hz = 160;
    EXPECT_EQ(highBandEdges(s), std::vector<double>({40, 80}));
    EXPECT_THROW(splitBands({}, s), InputError);
}

TEST(BandSplitResidual, AKnockFiveMillisecondsOffCostsLittle) {
    // The same knock (20 m/s^2) 5 ms later: in the time domain nearly twice its energy
    // (the 150 Hz waves are out of phase); by its envelope only the 5 ms slip of a 20 ms burst,
    // over one high band or per octave.
    const TimeHistory m = record([](double t) { return knock(t, 1.2, 20.0); });
    const TimeHistory s = record([](double t) { return knock(t, 1.205, 20.0); });
    const TimeHistory none = record([](double) { return 0.0; });
    EXPECT_GT(timeDomainRms(s, m, 1000, 3000), timeDomainRms(none, m, 1000, 3000));  // least squares prefers silence
    for (const BandSplitSettings& settings : {settings(), octaveSettings()}) {
        const BandSplit bm = splitBands({&m}, settings), bs = splitBands({&s}, settings),
                        b0 = splitBands({&none}, settings);
        const double late = bandSplitChannelRms(bs, bm, {"RL_az"}, 1000, 3000)[0];
        const double silent = bandSplitChannelRms(b0, bm, {"RL_az"}, 1000, 3000)[0];
        EXPECT_LT(late, 0.5 * silent) << highBandEdges(settings).size() << " band(s)";  // the band split prefers the knock
    }
}

TEST(BandSplitResidual, OctavesSeeWhereTheHighBandEnergySits) {
    // A 250 Hz burst where the measurement has a 60 Hz one of the same amplitude a: one
    // high-band envelope sees equal energy (both A / sqrt 2), so almost no residual; per
    // octave the two fall in different bands, and over the 0.2 s burst of a 1 s window the
    // residual is sqrt(0.2 (a^2 / 2 + a^2 / 2)) = a sqrt(0.2), less what the filters' skirts
    // leak into the neighbouring band (60 Hz keeps 0.87 of its amplitude in 40-80 Hz, 250 Hz
    // 0.97 in 160-400 Hz: 8 % less) and the ramps' missing energy (2 x 10 ms x 0.625 of 0.2 s:
    // 3 % less), so 0.89 a sqrt(0.2).
    const double a = 2.0;
    const TimeHistory m = record([a](double t) { return burst(t, 60, a); });
    const TimeHistory s = record([a](double t) { return burst(t, 250, a); });
    const double one = bandSplitChannelRms(splitBands({&s}, settings()), splitBands({&m}, settings()), {"RL_az"}, 1000, 3000)[0];
    const double octaves = bandSplitChannelRms(splitBands({&s}, octaveSettings()), splitBands({&m}, octaveSettings()),
                                               {"RL_az"}, 1000, 3000)[0];
    EXPECT_LT(one, 0.1 * a * std::sqrt(0.2));
    EXPECT_NEAR(octaves, 0.89 * a * std::sqrt(0.2), 0.03 * a * std::sqrt(0.2));
    EXPECT_THROW(bandSplitChannelRms(splitBands({&s}, octaveSettings()), splitBands({&m}, settings()), {"RL_az"}, 1000, 3000),
                 ComputationError);
}

TEST(BandSplitResidual, RunsKeepTheirKnockEnergyTheAverageLoses) {
    // Eight runs knocking at scattered instants (+-6 ms): their envelope is one knock's,
    // though the average of the runs has lost most of its high band.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> when(-0.006, 0.006);
    std::vector<TimeHistory> runs;
    for (int r = 0; r < 8; ++r) {
        const double t0 = 1.2 + when(rng);
        runs.push_back(record([t0](double t) { return knock(t, t0, 20.0); }));
    }
    std::vector<const TimeHistory*> all;
    for (const auto& r : runs) all.push_back(&r);
    const TimeHistory single = record([](double t) { return knock(t, 1.2, 20.0); });
    const BandSplit bRuns = splitBands(all, settings()), bSingle = splitBands({&single}, settings());
    double peakRuns = 0, peakSingle = 0;
    for (std::size_t k = 2000; k < 3000; ++k) {
        peakRuns = std::max(peakRuns, bRuns.envelopes[0].channels[0].values[k]);
        peakSingle = std::max(peakSingle, bSingle.envelopes[0].channels[0].values[k]);
    }
    EXPECT_GT(peakRuns, 0.85 * peakSingle);
    EXPECT_LT(peakRuns, 1.0 * peakSingle + 1e-9);
}

TEST(BandSplitResidual, SensorNoiseFloorIsRemoved) {
    // White noise of 0.3 m/s^2 throughout: without a floor its envelope is the noise's
    // high-band RMS (0.3 sqrt(960 / 1000) = 0.29); with the floor of the quiet segment only
    // the fluctuation of a 20 ms power estimate is left (about 2 B T = 38 degrees of freedom,
    // sqrt(0.09 sqrt(2 / 38)) ~ 0.07, well under a third of it).
    std::mt19937_64 rng(9);
    std::normal_distribution<double> g(0.0, 0.3);
    const TimeHistory m = record([&](double) { return g(rng); });
    BandSplitSettings noFloor = settings();
    noFloor.quietEnd_s = noFloor.quietBegin_s;
    const BandSplit floored = splitBands({&m}, settings()), raw = splitBands({&m}, noFloor);
    double meanFloored = 0, meanRaw = 0;
    for (std::size_t k = 1000; k < 3000; ++k) {
        meanFloored += floored.envelopes[0].channels[0].values[k] / 2000;
        meanRaw += raw.envelopes[0].channels[0].values[k] / 2000;
    }
    EXPECT_NEAR(meanRaw, 0.29, 0.02);
    EXPECT_LT(meanFloored, 0.35 * meanRaw);
}

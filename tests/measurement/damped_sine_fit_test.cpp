#include "measurement/damped_sine_fit.h"
#include "common/errors.h"
#include "loads/fir_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace forkbench;

namespace {
const double kPi = std::acos(-1.0);

/// Re(c exp((-sigma + i w)(t - tau))) for t >= tau.
double component(std::complex<double> c, double f, double sigma, double t, double tau) {
    if (t < tau) return 0.0;
    return std::real(c * std::exp(std::complex<double>(-sigma, 2 * kPi * f) * (t - tau)));
}

DampedSineProblem makeProblem(double fs, double length_s) {
    DampedSineProblem p;
    p.sampleRate_hz = fs;
    p.startTime_s = 0;
    p.onsetTimes_s = {0.5, 1.4};
    p.minFrequency_hz = 1;
    p.maxFrequency_hz = 10;
    const auto n = static_cast<std::size_t>(length_s * fs);
    // Two channels; lines (2.6 Hz, 0.7/s) and (3.3 Hz, 0.4/s); channel 1 has the second line reversed.
    const std::complex<double> c[2][2][2] = {{{{1.0, 0.5}, {2.0, -1.0}}, {{0.5, 0.2}, {-0.8, 0.3}}},
                                             {{{0.7, 0.1}, {-2.0, 1.0}}, {{0.2, 0.4}, {0.8, -0.3}}}};
    for (int h = 0; h < 2; ++h) {
        std::vector<double> x(n, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
            const double t = k / fs;
            for (int s = 0; s < 2; ++s)
                x[k] += component(c[h][s][0], 2.6, 0.7, t, p.onsetTimes_s[s]) +
                        component(c[h][s][1], 3.3, 0.4, t, p.onsetTimes_s[s]);
        }
        p.channels.push_back(x);
    }
    p.fitBegin = static_cast<std::size_t>(0.5 * fs);
    p.fitEnd = n;
    return p;
}
}  // namespace

TEST(DampedSineFit, RecoversFrequenciesDecaysAndAmplitudesOfCleanDecays) {
    const DampedSineProblem p = makeProblem(100, 5.0);
    const DampedSineFit fit = fitDampedSines(p, {{2.5, 1.0}, {3.4, 0.2}});
    ASSERT_EQ(fit.lines.size(), 2u);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(fit.lines[0].frequency_hz, 2.6, 1e-6);
    EXPECT_NEAR(fit.lines[0].decayRate_1ps, 0.7, 1e-5);
    EXPECT_NEAR(fit.lines[1].frequency_hz, 3.3, 1e-6);
    EXPECT_NEAR(fit.lines[1].decayRate_1ps, 0.4, 1e-5);
    EXPECT_NEAR(std::abs(fit.amplitude[0][0][1] - std::complex<double>(2.0, -1.0)), 0.0, 1e-5);
    EXPECT_NEAR(std::abs(fit.amplitude[1][1][0] - std::complex<double>(0.2, 0.4)), 0.0, 1e-5);
    EXPECT_GT(fit.explainedFraction, 1 - 1e-10);
}

TEST(DampedSineFit, FilteringDataAndBasisAlikeKeepsTheFitExact) {
    DampedSineProblem p = makeProblem(100, 5.0);
    // A long band-pass whose transients cover most of the record: the fit stays exact
    // because the basis goes through the same filter.
    const std::vector<double> taps = designFirBandpass(2.95, 2.0, 100, 0.5);
    for (auto& x : p.channels) x = applyFirZeroPhase(taps, x);
    p.filter = [&taps](const std::vector<double>& x) { return applyFirZeroPhase(taps, x); };
    const DampedSineFit fit = fitDampedSines(p, {{2.5, 1.0}, {3.4, 0.2}});
    EXPECT_NEAR(fit.lines[0].frequency_hz, 2.6, 1e-6);
    EXPECT_NEAR(fit.lines[1].frequency_hz, 3.3, 1e-6);
    EXPECT_NEAR(fit.lines[1].decayRate_1ps, 0.4, 1e-5);
    EXPECT_NEAR(std::abs(fit.amplitude[1][0][1] - std::complex<double>(-2.0, 1.0)), 0.0, 1e-4);
}

TEST(DampedSineFit, InconsistentInputIsRejected) {
    DampedSineProblem p = makeProblem(100, 2.0);
    EXPECT_THROW(fitDampedSines(p, {{12.0, 0.5}}), InputError);  // outside the bounds
    p.onsetTimes_s = {3.0};
    EXPECT_THROW(fitDampedSines(p, {{3.0, 0.5}}), InputError);  // onset after the record
    p = makeProblem(100, 2.0);
    p.channels[1].pop_back();
    EXPECT_THROW(fitDampedSines(p, {{3.0, 0.5}}), InputError);
}

// Sobol indices against the Ishigami function, whose indices are known in closed form
// (Ishigami and Homma 1990; Saltelli et al. 2010), and the Saltelli design's structure.
#include "campaign/sobol_indices.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 7.0, kB = 0.1;

/// f = sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3 (from the unit cube).
double ishigami(const std::vector<double>& u) {
    const double x1 = -kPi + 2 * kPi * u[0], x2 = -kPi + 2 * kPi * u[1], x3 = -kPi + 2 * kPi * u[2];
    return std::sin(x1) + kA * std::sin(x2) * std::sin(x2) + kB * std::pow(x3, 4) * std::sin(x1);
}

/// The partial variances by hand: V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8,
/// V13 = b^2 pi^8 (1/18 - 1/50), V3 = V12 = V23 = V123 = 0.
struct IshigamiTruth {
    double v1 = 0.5 * std::pow(1 + kB * std::pow(kPi, 4) / 5, 2);
    double v2 = kA * kA / 8;
    double v13 = kB * kB * std::pow(kPi, 8) * (1.0 / 18 - 1.0 / 50);
    double v = v1 + v2 + v13;
};

}  // namespace

TEST(SaltelliDesign, BlocksOfAThenBThenAWithOneColumnFromB) {
    const auto x = saltelliDesign(3, 4);
    ASSERT_EQ(x.size(), 4u * (3 + 2));
    for (std::size_t j = 0; j < 4; ++j) {
        const auto& a = x[j * 5];
        const auto& b = x[j * 5 + 1];
        for (std::size_t i = 0; i < 3; ++i) {
            const auto& ab = x[j * 5 + 2 + i];
            for (std::size_t d = 0; d < 3; ++d) EXPECT_EQ(ab[d], d == i ? b[d] : a[d]);
        }
        EXPECT_NE(a, b);
    }
    EXPECT_THROW(saltelliDesign(0, 4), InputError);
    EXPECT_THROW(saltelliDesign(2, 1), InputError);
}

TEST(SobolIndices, IshigamiFunctionMatchesItsAnalyticIndices) {
    // Published values: S = 0.3139, 0.4424, 0; ST = 0.5576, 0.4424, 0.2437.
    const IshigamiTruth t;
    const double S[3] = {t.v1 / t.v, t.v2 / t.v, 0.0};
    const double ST[3] = {(t.v1 + t.v13) / t.v, t.v2 / t.v, t.v13 / t.v};
    EXPECT_NEAR(S[0], 0.3139, 1e-4);
    EXPECT_NEAR(ST[2], 0.2437, 1e-4);
    const int N = 8192;
    std::vector<double> f;
    for (const auto& u : saltelliDesign(3, N)) f.push_back(ishigami(u));
    const SobolIndices s = estimateSobolIndices(f, 3, 200, 7);
    EXPECT_EQ(s.baseSamplesUsed, N);
    EXPECT_NEAR(s.variance, t.v, 0.02 * t.v);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.first[i].value, S[i], 0.02) << "S" << i + 1;
        EXPECT_NEAR(s.total[i].value, ST[i], 0.02) << "ST" << i + 1;
        // The intervals bracket the estimate and are narrow at this N.
        EXPECT_LE(s.first[i].lower, s.first[i].value);
        EXPECT_GE(s.first[i].upper, s.first[i].value);
        EXPECT_LT(s.total[i].upper - s.total[i].lower, 0.1);
    }
}

TEST(SobolIndices, FewSamplesGiveWideIntervalsThatStillHoldTheTruth) {
    const IshigamiTruth t;
    std::vector<double> f;
    for (const auto& u : saltelliDesign(3, 256)) f.push_back(ishigami(u));
    const SobolIndices s = estimateSobolIndices(f, 3, 500, 11);
    EXPECT_LE(s.total[0].lower, (t.v1 + t.v13) / t.v);
    EXPECT_GE(s.total[0].upper, (t.v1 + t.v13) / t.v);
    EXPECT_LE(s.first[1].lower, t.v2 / t.v);
    EXPECT_GE(s.first[1].upper, t.v2 / t.v);
    EXPECT_GT(s.total[0].upper - s.total[0].lower, 0.02);
}

TEST(SobolIndices, AFailedRunDropsItsWholeBlockAndBadInputIsRefused) {
    std::vector<double> f;
    for (const auto& u : saltelliDesign(3, 64)) f.push_back(ishigami(u));
    f[5 * 3 + 4] = NAN;  // block 3, A_B^3
    EXPECT_EQ(estimateSobolIndices(f, 3, 10, 1).baseSamplesUsed, 63);
    // Same seed, same answer.
    EXPECT_EQ(estimateSobolIndices(f, 3, 50, 1).total[2].lower, estimateSobolIndices(f, 3, 50, 1).total[2].lower);
    EXPECT_THROW(estimateSobolIndices(std::vector<double>(f.begin(), f.end() - 1), 3, 10, 1), InputError);
    EXPECT_THROW(estimateSobolIndices(std::vector<double>(20, 1.0), 3, 10, 1), InputError);  // no variance
}

TEST(SobolIndices, AnOffsetOfTheOutputChangesNoIndex) {
    // Indices are shares of the variance: f + 1000 (a pk1 of 30 m/s^2 varying by a few is
    // such a case) must give the indices of f, which the centred first-order estimator does.
    std::vector<double> f, shifted;
    for (const auto& u : saltelliDesign(3, 128)) {
        f.push_back(ishigami(u));
        shifted.push_back(ishigami(u) + 1000.0);
    }
    const SobolIndices a = estimateSobolIndices(f, 3, 100, 5), b = estimateSobolIndices(shifted, 3, 100, 5);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.first[i].value, b.first[i].value, 1e-6);
        EXPECT_NEAR(a.total[i].value, b.total[i].value, 1e-6);
        EXPECT_NEAR(a.first[i].upper, b.first[i].upper, 1e-6);
    }
}

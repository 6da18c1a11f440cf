// The three designs against their defining properties and published values.
#include "campaign/design_of_experiments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace forkbench;

TEST(FullGridDesign, EveryCombinationOfEquallySpacedLevelsLastDimensionFastest) {
    const auto g = fullGridDesign(2, 3);
    ASSERT_EQ(g.size(), 9u);
    EXPECT_EQ(g[0], (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(g[1], (std::vector<double>{0.0, 0.5}));
    EXPECT_EQ(g[5], (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(g[8], (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(fullGridDesign(3, 1), (std::vector<std::vector<double>>{{0.5, 0.5, 0.5}}));
}

TEST(LatinHypercubeDesign, EachStratumOfEachDimensionHoldsOnePoint) {
    const int n = 37, d = 4;
    const auto x = latinHypercubeDesign(d, n, 12345);
    ASSERT_EQ(x.size(), static_cast<std::size_t>(n));
    for (int j = 0; j < d; ++j) {
        std::set<int> strata;
        for (const auto& p : x) {
            ASSERT_GE(p[j], 0.0);
            ASSERT_LT(p[j], 1.0);
            strata.insert(static_cast<int>(std::floor(p[j] * n)));
        }
        EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << j;
    }
}

TEST(LatinHypercubeDesign, TheSeedFixesThePointsAndAnotherSeedMovesThem) {
    EXPECT_EQ(latinHypercubeDesign(3, 10, 7), latinHypercubeDesign(3, 10, 7));
    EXPECT_NE(latinHypercubeDesign(3, 10, 7), latinHypercubeDesign(3, 10, 8));
    // The dimensions are paired by independent permutations, not all alike.
    const auto x = latinHypercubeDesign(2, 50, 3);
    int same = 0;
    for (const auto& p : x) same += std::floor(p[0] * 50) == std::floor(p[1] * 50);
    EXPECT_LT(same, 10);
}

TEST(SobolDesign, FirstPointsAreTheSobolSequenceWithoutTheOrigin) {
    // The two-dimensional Sobol sequence (Sobol 1967; Joe and Kuo's direction numbers agree
    // with Sobol's for the first dimensions): 1/2, then 3/4 1/4, 1/4 3/4, 3/8 3/8, 7/8 7/8.
    const auto s = sobolDesign(2, 5);
    const std::vector<std::vector<double>> expected{{0.5, 0.5}, {0.75, 0.25}, {0.25, 0.75}, {0.375, 0.375}, {0.875, 0.875}};
    EXPECT_EQ(s, expected);
}

TEST(SobolDesign, EveryDyadicPrefixFillsItsIntervalsOncePerDimension) {
    // The first 2^k - 1 points and the origin are a (0, k, 1)-net in each dimension: one point
    // in each interval [i / 2^k, (i + 1) / 2^k).
    const int k = 6, n = (1 << k) - 1;
    const auto s = sobolDesign(5, n);
    for (int j = 0; j < 5; ++j) {
        std::set<int> cells{0};  // the origin, left out of the design
        for (const auto& p : s) cells.insert(static_cast<int>(p[j] * (1 << k)));
        EXPECT_EQ(cells.size(), static_cast<std::size_t>(1 << k)) << "dimension " << j;
    }
}

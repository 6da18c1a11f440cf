// The per-run statistics of the diagnosis's significance test, against hand calculations.
#include "diagnosis/heldout_comparison.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

TEST(HeldoutComparison, MeanAndStandardErrorByHand) {
    // 1, 2, 3, 6: mean 3, sample variance (4 + 1 + 0 + 9) / 3 = 14/3, SE sqrt(14/3 / 4).
    const MeanAndError m = meanAndStandardError({1, 2, 3, 6});
    EXPECT_DOUBLE_EQ(m.mean, 3.0);
    EXPECT_NEAR(m.standardError, std::sqrt(14.0 / 12.0), 1e-12);
    EXPECT_TRUE(std::isinf(meanAndStandardError({2}).standardError));
    EXPECT_THROW(meanAndStandardError({}), InputError);
}

TEST(HeldoutComparison, APairedReductionIsNotDilutedByScatteredRuns) {
    // Four runs whose base residuals differ ninefold (their own scatter), each lowered by
    // 0.01 +- 0.001 (m/s^2)^2. Reductions 0.011, 0.009, 0.011, 0.009: mean 0.01, sample
    // deviation sqrt(4e-6 / 3), SE sqrt(4e-6 / 12), t = 0.01 / 5.77e-4 = 17.3. The relative
    // gains 1 - sqrt(0.029 / 0.04) = 14.9 %, 1.26 %, 6.31 % and 2.85 % scatter so much that
    // their mean (6.32 %) is only 2.1 standard errors (3.0 %): the same improvement would
    // fail a test at t > 3.
    const std::vector<double> base = {0.04, 0.36, 0.09, 0.16};
    const std::vector<double> candidate = {0.029, 0.351, 0.079, 0.151};
    const HeldoutRunComparison c = compareHeldoutRuns(base, candidate);
    EXPECT_NEAR(c.reduction.mean, 0.01, 1e-12);
    EXPECT_NEAR(c.reduction.standardError, std::sqrt(4e-6 / 12), 1e-12);
    EXPECT_NEAR(c.t, 0.01 / std::sqrt(4e-6 / 12), 1e-6);
    EXPECT_GT(c.t, 17.0);
    EXPECT_NEAR(c.gain_pct.mean, (14.85 + 1.258 + 6.311 + 2.853) / 4, 0.01);
    EXPECT_LT(c.gain_pct.mean / c.gain_pct.standardError, 2.2);
}

TEST(HeldoutComparison, AWorseCandidateHasNegativeT) {
    const HeldoutRunComparison c = compareHeldoutRuns({0.1, 0.2, 0.3}, {0.11, 0.22, 0.31});
    EXPECT_LT(c.t, 0.0);
    EXPECT_LT(c.gain_pct.mean, 0.0);
    // The same reduction (0.125, exact in binary) in every run: no scatter, t infinite.
    EXPECT_TRUE(std::isinf(compareHeldoutRuns({0.5, 0.25}, {0.375, 0.125}).t));
}

TEST(HeldoutComparison, MismatchedRunsAreAnError) {
    EXPECT_THROW(compareHeldoutRuns({0.1, 0.2}, {0.1}), InputError);
    EXPECT_THROW(compareHeldoutRuns({}, {}), InputError);
    EXPECT_THROW(compareHeldoutRuns({0.0, 0.2}, {0.1, 0.1}), InputError);
}

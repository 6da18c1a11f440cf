// Number-to-text rules (common/number_format.h), against values written out by hand.
#include "common/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace forkbench {
namespace {

TEST(NumberFormat, ShortestRoundTrip) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(2.5), "2.5");
    EXPECT_EQ(formatNumber(-3.0), "-3");
    EXPECT_EQ(formatNumber(1e-5), "1e-05");
    const double third = 1.0 / 3.0;
    EXPECT_EQ(std::strtod(formatNumber(third).c_str(), nullptr), third);
}

TEST(NumberFormat, NonFiniteValuesHaveOneSpelling) {
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(formatNumber(-std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, SignificantDigitsAsIostreamDoes) {
    EXPECT_EQ(formatSignificant(0.012345, 3), "0.0123");
    EXPECT_EQ(formatSignificant(602.2844, 6), "602.284");
    EXPECT_EQ(formatSignificant(1e-5, 3), "1e-05");
    EXPECT_EQ(formatSignificant(123456.0, 3), "1.23e+05");
}

TEST(NumberFormat, FixedDecimals) {
    EXPECT_EQ(formatFixed(1.23456, 2), "1.23");
    EXPECT_EQ(formatFixed(7.0, 0), "7");
    EXPECT_EQ(formatFixed(-0.001, 2), "-0.00");  // the sign stays; the report drops it
}

}  // namespace
}  // namespace forkbench

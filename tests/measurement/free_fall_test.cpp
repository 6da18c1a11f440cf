#include "measurement/free_fall.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace forkbench;

TEST(FreeFall, FindsPlateausAndIgnoresSwingsThroughMinusOneG) {
    const double fs = 2000, pi = std::acos(-1.0);
    std::vector<double> t, a;
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (int k = 0; k < 6000; ++k) {
        const double time = k / fs;
        double v = noise(rng);
        if (time >= 0.5 && time < 0.58) v += -9.81;                          // 80 ms flight
        else if (time >= 1.0 && time < 2.0) v += 12.0 * std::sin(2 * pi * 3.8 * time);  // swings through -g
        else if (time >= 2.2 && time < 2.21) v += -9.81;                     // 10 ms dip: too short
        t.push_back(time);
        a.push_back(v);
    }
    const auto plateaus = findFreeFallPlateaus(t, a);
    ASSERT_EQ(plateaus.size(), 1u);
    EXPECT_NEAR(plateaus[0].begin_s, 0.5, 1e-9);
    EXPECT_NEAR(plateaus[0].end_s, 0.58, 1e-9);
    EXPECT_NEAR(plateaus[0].duration_s(), 0.08, 1e-9);
    EXPECT_NEAR(plateaus[0].mean_mps2, -9.81, 0.05);
}

TEST(FreeFall, ToleranceAndMinimumDurationAreHonoured) {
    std::vector<double> t, a;
    for (int k = 0; k < 100; ++k) {
        t.push_back(k * 0.001);
        a.push_back(k >= 10 && k < 40 ? -9.81 + 0.5 : 0.0);  // 30 ms at 0.5 m/s^2 from -g
    }
    EXPECT_EQ(findFreeFallPlateaus(t, a).size(), 1u);         // exactly the minimum duration
    FreeFallOptions tight;
    tight.tolerance_mps2 = 0.4;
    EXPECT_TRUE(findFreeFallPlateaus(t, a, tight).empty());
    FreeFallOptions longer;
    longer.minDuration_s = 0.031;
    EXPECT_TRUE(findFreeFallPlateaus(t, a, longer).empty());
    EXPECT_THROW(findFreeFallPlateaus(t, std::vector<double>(3, 0.0)), InputError);
}

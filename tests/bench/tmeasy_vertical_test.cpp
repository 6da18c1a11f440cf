// TMeasy vertical characteristic: the published worked example (Rill; restated in
// docs/reference-figures.md) and the consistency of the two parameterisations.
#include "bench/tmeasy_vertical.h"
#include "common/errors.h"

#include <gtest/gtest.h>

using namespace forkbench;

TEST(TmeasyVertical, PublishedTableGivesStiffnessAtPayloadAndTwicePayload) {
    const std::vector<double> dz_m{0, 5.3e-3, 7.9e-3, 10.3e-3, 12.5e-3, 14.2e-3, 15.9e-3, 17.0e-3};
    const std::vector<double> fz_N{0, 6e3, 12e3, 18e3, 24e3, 30e3, 36e3, 42e3};
    const TmeasyVerticalSpec law = fitTmeasyVertical(dz_m, fz_N);
    // kN/mm = 1e6 N/m
    EXPECT_NEAR(calcTmeasyStiffness(law, 20e3) / 1e6, 2.98, 0.01);
    EXPECT_NEAR(calcTmeasyStiffness(law, 40e3) / 1e6, 4.17, 0.01);
    // The fit passes close to the table (residuals of a few per cent of 42 kN at most).
    for (std::size_t i = 0; i < dz_m.size(); ++i)
        EXPECT_NEAR(calcTmeasyNormalForce(law, dz_m[i], 0.0), fz_N[i], 2.5e3) << "dz = " << dz_m[i];
}

TEST(TmeasyVertical, TwoStiffnessesReproduceTheFit) {
    const TmeasyVerticalSpec fit = fitTmeasyVertical({0.005, 0.01, 0.015}, {5e3, 12e3, 21e3});
    const double cN = calcTmeasyStiffness(fit, 10e3), c2N = calcTmeasyStiffness(fit, 20e3);
    const TmeasyVerticalSpec law = makeTmeasyVertical(10e3, cN, c2N);
    EXPECT_NEAR(law.a1_N_per_m, fit.a1_N_per_m, 1e-6 * fit.a1_N_per_m);
    EXPECT_NEAR(law.a2_N_per_m2, fit.a2_N_per_m2, 1e-6 * fit.a2_N_per_m2);
    // Deflection inverts the force law.
    const double dz = calcTmeasyDeflection(law, 15e3);
    EXPECT_NEAR(calcTmeasyNormalForce(law, dz, 0.0), 15e3, 1e-6);
}

TEST(TmeasyVertical, DampingAddsAndTheContactNeverPulls) {
    TmeasyVerticalSpec law = makeTmeasyVertical(10e3, 2e6, 2.5e6);
    law.damping_N_s_per_m = 1e4;
    const double f0 = calcTmeasyNormalForce(law, 0.004, 0.0);
    EXPECT_NEAR(calcTmeasyNormalForce(law, 0.004, 0.1), f0 + 1e3, 1e-9);
    EXPECT_DOUBLE_EQ(calcTmeasyNormalForce(law, 0.004, -100.0), 0.0);
    EXPECT_DOUBLE_EQ(calcTmeasyNormalForce(law, -0.001, 0.0), 0.0);
}

TEST(TmeasyVertical, NonPhysicalInputsAreRejected) {
    EXPECT_THROW(makeTmeasyVertical(10e3, 2e6, 3e6), InputError);  // c_2N >= sqrt(2) c_N: a1 imaginary
    EXPECT_THROW(makeTmeasyVertical(10e3, 2e6, 1e6), InputError);  // softening
    EXPECT_THROW(fitTmeasyVertical({0.01}, {1e3, 2e3}), InputError);
    EXPECT_THROW(fitTmeasyVertical({0, 0.01}, {0, 1e3}), InputError);
}

// The bushing laws do what their physics says, direction by direction.
#include "bench/bushing.h"

#include <gtest/gtest.h>

using namespace forkbench;

namespace {
BushingDeflection deflection(SimTK::Vec3 d, SimTK::Vec3 v = SimTK::Vec3(0)) {
    BushingDeflection x;
    x.translation_m = d;
    x.translationRate_mps = v;
    return x;
}
BushingLawSpec law(BushingLawType type) {
    BushingLawSpec s;
    s.law = type;
    s.stiffness_translation_N_per_m = {1e6, 2e6, 3e6};
    s.damping_translation_N_s_per_m = {1e3, 1e3, 1e3};
    return s;
}
}  // namespace

TEST(BushingLaws, LinearIsHookeAndDashpot) {
    const auto l = makeBushingLaw(law(BushingLawType::Linear));
    const BushingLoad f = l->calcLoad(deflection({0.001, -0.002, 0.0}, {0, 0, 0.5}));
    EXPECT_DOUBLE_EQ(f.force_A[0], -1000.0);
    EXPECT_DOUBLE_EQ(f.force_A[1], 4000.0);
    EXPECT_DOUBLE_EQ(f.force_A[2], -500.0);
}

TEST(BushingLaws, DeadBandGivesNoForceInsideTheGap) {
    BushingLawSpec s = law(BushingLawType::DeadBand);
    s.gap_translation_m = {0.002, 0.002, 0.002};
    const auto l = makeBushingLaw(s);
    // Inside the play: no damping and only the residual 1e-4 k of the stiffness (the stop
    // comes in over 1 % of the gap: at 75 % of the gap it adds 1e-5 of the residual force).
    const BushingLoad inside = l->calcLoad(deflection({0.0015, -0.0015, 0.001}, {1, 1, 1}));
    EXPECT_NEAR(inside.force_A[0], -1e-4 * 1e6 * 0.0015, 1e-5 * 1e-4 * 1e6 * 0.0015);
    EXPECT_LT(inside.force_A.norm(), 1e-3 * 1e6 * 0.001);
    // Beyond the gap: the spring acts on the excess only.
    EXPECT_NEAR(l->calcLoad(deflection({0.003, 0, 0})).force_A[0], -1e6 * 0.001, 1e-4 * 1e6 * 0.003 + 1e-9);
    EXPECT_NEAR(l->calcLoad(deflection({0, -0.005, 0})).force_A[1], 2e6 * 0.003, 1e-4 * 2e6 * 0.005 + 1e-9);
}

TEST(BushingLaws, ProgressiveStiffnessDoublesAtTheReference) {
    BushingLawSpec s = law(BushingLawType::Progressive);
    s.progressive_reference_m = 0.01;
    const auto l = makeBushingLaw(s);
    // Secant stiffness k (1 + (d/d_ref)^2): 2 k at d = d_ref.
    EXPECT_NEAR(l->calcLoad(deflection({0, 0, 0.01})).force_A[2], -2 * 3e6 * 0.01, 1e-6);
    EXPECT_NEAR(l->calcLoad(deflection({0, 0, 1e-5})).force_A[2], -3e6 * 1e-5, 1e-5 * 3e6 * 1e-5);
}

// The stop engages smoothly: continuous stiffness from the residual to k across the end of
// the play (a kink there stalls the static solve of a joint resting at its stop).
TEST(BushingLaws, DeadBandStopEngagesWithoutAKink) {
    BushingLawSpec s = law(BushingLawType::DeadBand);
    s.gap_translation_m = {0.002, 0.002, 0.002};
    const auto l = makeBushingLaw(s);
    auto stiffness = [&](double d) {
        const double h = 1e-7;
        return -(l->calcLoad(deflection({d + h, 0, 0})).force_A[0] - l->calcLoad(deflection({d - h, 0, 0})).force_A[0]) / (2 * h);
    };
    double previous = stiffness(0.0015);
    EXPECT_NEAR(previous, 1e-4 * 1e6, 1e-2 * 1e-4 * 1e6);
    for (double d = 0.0015; d < 0.0025; d += 1e-6) {
        const double k = stiffness(d);
        EXPECT_GE(k, previous - 1e-3 * 1e6) << d;             // stiffens monotonically
        EXPECT_LT(k - previous, 0.02 * 1e6) << d;             // never jumps by 2 % of k per micron
        previous = k;
    }
    EXPECT_NEAR(previous, 1e6 * (1 + 1e-4), 1e-3 * 1e6);
}

TEST(BushingLaws, SupportPushesOnlyAndFrictionOpposesSliding) {
    BushingLawSpec s = law(BushingLawType::Support);
    s.gap_translation_m = {0.004, 0.004, 0};
    s.friction_mu = 0.3;
    const auto l = makeBushingLaw(s);
    // Lifted off its flange: nothing vertical, no friction; only the residual play stiffness.
    const BushingLoad lifted = l->calcLoad(deflection({0.001, 0, 0.0005}, {0.2, 0, -0.1}));
    EXPECT_EQ(lifted.force_A[2], 0.0);
    EXPECT_NEAR(lifted.force_A[0], -1e-4 * 1e6 * 0.001, 1e-12);
    // Resting (compressed 1 mm), sliding forward inside the play: friction mu Fz backwards.
    const BushingLoad f = l->calcLoad(deflection({0.001, 0, -0.001}, {0.5, 0, 0}));
    EXPECT_NEAR(f.force_A[2], 3e6 * 0.001, 1e-9);
    EXPECT_NEAR(f.force_A[0], -0.3 * 3e6 * 0.001, 1e-4 * 1e6 * 0.001 + 1e-3);
    // Separating fast: the damping cannot pull it down.
    EXPECT_EQ(l->calcLoad(deflection({0, 0, -0.0001}, {0, 0, 10.0})).force_A[2], 0.0);
    // Against the wall: the wall spring acts on the excess beyond the play.
    EXPECT_NEAR(l->calcLoad(deflection({-0.006, 0, 0.001})).force_A[0], 1e6 * 0.002, 1e-4 * 1e6 * 0.006 + 1e-6 * 1e6 * 0.002);
}

TEST(BushingLaws, StrappedSupportPullsWithItsPreload) {
    // A strap of 5 kN: pressed 1 mm into the 3e6 N/m stop the child feels 3 kN - 5 kN
    // = -2 kN (held down); lifted 1 mm, the stop gives nothing and the strap still pulls 5 kN.
    BushingLawSpec s = law(BushingLawType::Support);
    s.damping_translation_N_s_per_m = {0, 0, 0};
    s.support_preload_N = 5000;
    const auto l = makeBushingLaw(s);
    EXPECT_NEAR(l->calcLoad(deflection({0, 0, -0.001})).force_A[2], -2000.0, 1e-9);
    EXPECT_NEAR(l->calcLoad(deflection({0, 0, 0.001})).force_A[2], -5000.0, 1e-9);
}

// The verdict rule from hand-made numbers: the lowest criterion wins only below the base
// model's, with a held-out gain of at least the minimum and a per-run t above t_critical;
// the first in catalogue order on a tie; otherwise none.
#include "diagnosis/diagnosis_verdict.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {
const VerdictRule kRule{3.0, 2.0};  // minimum gain 3 %, t_critical 2
}  // namespace

TEST(Verdict, LowestCriterionBelowBaseAndSignificantWins) {
    const Verdict v = chooseVerdict(100.0, {{95.0, 5.0, 3.0}, {90.0, 8.0, 4.0}, {97.0, 4.0, 2.5}}, kRule);
    ASSERT_TRUE(v.cause);
    EXPECT_EQ(*v.cause, 1u);
    ASSERT_TRUE(v.best);
    EXPECT_EQ(*v.best, 1u);
    EXPECT_EQ(v.significant, (std::vector<bool>{true, true, true}));
}

TEST(Verdict, NoneWhenNoCriterionIsBelowTheBase) {
    // Significant by gain and t, but the criterion does not beat the base model's: it does
    // not earn its parameters. Equal to the base is not below it.
    const Verdict v = chooseVerdict(100.0, {{101.0, 10.0, 5.0}, {100.0, 9.0, 5.0}}, kRule);
    EXPECT_FALSE(v.cause);
    ASSERT_TRUE(v.best);
    EXPECT_EQ(*v.best, 1u);  // the lowest criterion, reported as the best of the rest
}

TEST(Verdict, GainBelowTheMinimumIsNotNamed) {
    const Verdict v = chooseVerdict(100.0, {{90.0, 2.99, 10.0}}, kRule);
    EXPECT_FALSE(v.cause);
    EXPECT_EQ(v.significant, (std::vector<bool>{false}));
    // Exactly the minimum passes (>=).
    const Verdict atMinimum = chooseVerdict(100.0, {{90.0, 3.0, 10.0}}, kRule);
    ASSERT_TRUE(atMinimum.cause);
    EXPECT_EQ(*atMinimum.cause, 0u);
}

TEST(Verdict, TTestMustPassStrictly) {
    EXPECT_FALSE(chooseVerdict(100.0, {{90.0, 10.0, 2.0}}, kRule).cause);      // t == t_critical
    EXPECT_FALSE(chooseVerdict(100.0, {{90.0, 10.0, 1.0}}, kRule).cause);
    EXPECT_TRUE(chooseVerdict(100.0, {{90.0, 10.0, 2.0001}}, kRule).cause);
    // With fewer than two held-out runs t_critical is infinite: nothing passes.
    const VerdictRule noTest{3.0, INFINITY};
    EXPECT_FALSE(chooseVerdict(100.0, {{90.0, 10.0, 1e300}}, noTest).cause);
}

TEST(Verdict, ALowerCriterionThatFailsTheTestDoesNotBlockASignificantOne) {
    const Verdict v = chooseVerdict(100.0, {{80.0, 20.0, 1.5}, {95.0, 4.0, 2.5}}, kRule);
    ASSERT_TRUE(v.cause);
    EXPECT_EQ(*v.cause, 1u);
    ASSERT_TRUE(v.best);
    EXPECT_EQ(*v.best, 0u);
    EXPECT_EQ(v.significant, (std::vector<bool>{false, true}));
}

TEST(Verdict, TiesGoToTheFirstCandidate) {
    const Verdict v = chooseVerdict(100.0, {{97.0, 1.0, 0.0}, {90.0, 5.0, 3.0}, {90.0, 6.0, 9.0}}, kRule);
    ASSERT_TRUE(v.cause);
    EXPECT_EQ(*v.cause, 1u);
    ASSERT_TRUE(v.best);
    EXPECT_EQ(*v.best, 1u);
}

TEST(Verdict, NoCandidatesNoVerdict) {
    const Verdict v = chooseVerdict(100.0, {}, kRule);
    EXPECT_FALSE(v.cause);
    EXPECT_FALSE(v.best);
    EXPECT_TRUE(v.significant.empty());
}

TEST(Verdict, CriterionAndGainByHand) {
    // BIC = N ln(ms) + k ln(N): N = 100, ms = e^-1, k = 2 -> -100 + 2 ln 100.
    EXPECT_NEAR(heldoutCriterion(std::exp(-1.0), 2, 100.0), -100.0 + 2 * std::log(100.0), 1e-12);
    // Base RMS 2, candidate mean square 2.56 (RMS 1.6): 20 % gain.
    EXPECT_NEAR(heldoutGain_pct(2.0, 2.56), 20.0, 1e-12);
    EXPECT_NEAR(heldoutGain_pct(2.0, 4.0), 0.0, 1e-12);
}

TEST(Verdict, CriticalTOfTheBonferroniTest) {
    // Student t quantiles (tables): 4 degrees of freedom, one-sided 5 %: 2.1318; 2.5 %: 2.7764.
    EXPECT_NEAR(perRunTCritical(5, 1, 0.05), 2.131847, 1e-5);
    EXPECT_NEAR(perRunTCritical(5, 2, 0.05), 2.776445, 1e-5);
    EXPECT_NEAR(perRunTCritical(5, 0, 0.05), 2.131847, 1e-5);  // no candidates: as one
    EXPECT_TRUE(std::isinf(perRunTCritical(1, 3, 0.05)));
}

TEST(Verdict, ACandidateThatDoesNotShowItsPhysicsIsNeverNamed) {
    // The lowest criterion, significant, but absorbing or beaten by its control (physical
    // false): the next one that passes every check is named, and none if there is none.
    const Verdict v = chooseVerdict(100.0, {{80.0, 20.0, 6.0, false}, {90.0, 8.0, 4.0, true}}, kRule);
    ASSERT_TRUE(v.cause);
    EXPECT_EQ(*v.cause, 1u);
    ASSERT_TRUE(v.best);
    EXPECT_EQ(*v.best, 0u);
    EXPECT_FALSE(chooseVerdict(100.0, {{80.0, 20.0, 6.0, false}}, kRule).cause);
}

TEST(Verdict, ACandidateLeftUnnamedSaysWhichStatisticalTestItFails) {
    // Each part of the rule on its own, with the numbers: gain 2.5 % < 3 %, t 1.5 <= 2, BIC 101 >= 100.
    const auto all = statisticalShortfalls({101.0, 2.5, 1.5}, kRule, 100.0);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_NE(all[0].find("2.5 % is below the minimum 3 %"), std::string::npos) << all[0];
    EXPECT_NE(all[1].find("t = 1.5 is not above t_critical 2"), std::string::npos) << all[1];
    EXPECT_NE(all[2].find("not below the base model's 100"), std::string::npos) << all[2];
    // A large gain that the runs cannot separate from their scatter: only the t test fails.
    const auto onlyT = statisticalShortfalls({90.0, 37.0, 1.9}, kRule, 100.0);
    ASSERT_EQ(onlyT.size(), 1u);
    EXPECT_NE(onlyT[0].find("not significant run by run"), std::string::npos);
    // Exactly t_critical is not above it; a candidate passing every part has nothing to say.
    EXPECT_EQ(statisticalShortfalls({90.0, 5.0, 2.0}, kRule, 100.0).size(), 1u);
    EXPECT_TRUE(statisticalShortfalls({90.0, 5.0, 2.01}, kRule, 100.0).empty());
}

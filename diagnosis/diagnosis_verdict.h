#pragma once
/// The verdict of a diagnosis from the numbers of the assessed models, with no I/O: the
/// criterion, the held-out gain and the per-run test (docs/design.md).
///
///   criterion  BIC = N ln(mean square held-out residual) + k ln(N)
///   gain       100 (base RMS - candidate RMS) / base RMS on the held-out average
///   test       paired, one-sided Student t of the per-run mean-square reduction
///              (heldout_comparison.h) at falseAlarm / (candidates), Bonferroni
///
/// The verdict is the candidate with the lowest criterion among those below the base
/// model's whose gain is at least the minimum, whose t exceeds t_critical, and that shows
/// its own physics (`physical`: its signature's held-out residual falls, no parameter that
/// carries its effect sits at the bound opposite its neutral value, it beats its control:
/// diagnosis_judgement.h); the first in catalogue order on a tie. Otherwise none.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// BIC of a model with k fitted parameters on a held-out residual of mean square
/// `meanSquare`, with nEff effective independent samples.
double heldoutCriterion(double meanSquare, int k, double nEff);

/// The held-out gain [%] of a model of mean square `meanSquare` over the base model's RMS.
double heldoutGain_pct(double baseRms, double meanSquare);

/// The one-sided critical t at falseAlarm / max(1, candidates) with heldoutRuns - 1 degrees
/// of freedom; infinite with fewer than two held-out runs (no test can pass).
double perRunTCritical(std::size_t heldoutRuns, std::size_t candidates, double falseAlarm);

/// What the verdict reads of one assessed candidate.
struct VerdictNumbers {
    double criterion = 0;  ///< BIC
    double gain_pct = 0;   ///< held-out gain
    double t = 0;          ///< the per-run test's t
    bool physical = true;  ///< signature, absorbing and control checks all pass
};

struct VerdictRule {
    double minimumGain_pct = 0;
    double tCritical = 0;
};

struct Verdict {
    std::optional<std::size_t> cause;      ///< index of the named candidate, none if empty
    std::optional<std::size_t> best;       ///< the lowest criterion of all (for "none" evidence)
    std::vector<bool> significant;         ///< per candidate: gain and t test both pass
};

/// Gain >= minimumGain_pct and t > tCritical.
bool isSignificant(const VerdictNumbers& candidate, const VerdictRule& rule);

Verdict chooseVerdict(double baseCriterion, const std::vector<VerdictNumbers>& candidates, const VerdictRule& rule);

/// The statistical parts of the rule a candidate fails, one sentence each, with its numbers
/// (the physical checks give their own: PhysicsChecks::reasons): a gain below the minimum,
/// a t not above t_critical, a criterion not below the base model's. Empty if it passes
/// them all.
std::vector<std::string> statisticalShortfalls(const VerdictNumbers& candidate, const VerdictRule& rule,
                                               double baseCriterion);

}  // namespace forkbench

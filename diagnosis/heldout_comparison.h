#pragma once
/// How a candidate model compares with the base model on the held-out runs, one by one:
/// the statistics of the diagnosis's per-run significance test.
///
/// The test is paired on the loss: per held-out run r, d_r = (base mean square residual) -
/// (candidate's), and the candidate is significant when mean(d) exceeds t_critical standard
/// errors (a one-sided paired Student t test; the runs are independent repetitions of the
/// crossing). Not on the relative gain per run, 1 - sqrt(candidate / base): a run with much
/// scatter of its own (its speed, its timing) has a large residual under both models, and
/// dividing by it dilutes the same reduction into a small, noisy percentage. The relative
/// gains are reported as well, as what an engineer reads.
#include <vector>

namespace forkbench {

struct MeanAndError {
    double mean = 0;
    double standardError = 0;  ///< sample standard deviation / sqrt(n); infinite for n < 2
};

/// @throws InputError for no values.
MeanAndError meanAndStandardError(const std::vector<double>& values);

struct HeldoutRunComparison {
    MeanAndError gain_pct;         ///< per run 100 (1 - sqrt(candidate / base))
    MeanAndError reduction;        ///< per run base - candidate mean square, (m/s^2)^2
    double t = 0;                  ///< reduction.mean / reduction.standardError
};

/// @param baseMs, candidateMs  the mean square residual of each held-out run (same order).
/// @throws InputError if the lists are empty, differ in length or a base value is not positive.
HeldoutRunComparison compareHeldoutRuns(const std::vector<double>& baseMs, const std::vector<double>& candidateMs);

}  // namespace forkbench

#include "diagnosis/diagnosis_verdict.h"
#include "diagnosis/diagnosis_settings.h"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>

namespace forkbench {

double heldoutCriterion(double meanSquare, int k, double nEff) {
    return nEff * std::log(meanSquare) + k * std::log(nEff);
}

double heldoutGain_pct(double baseRms, double meanSquare) { return 100.0 * (baseRms - std::sqrt(meanSquare)) / baseRms; }

double perRunTCritical(std::size_t heldoutRuns, std::size_t candidates, double falseAlarm) {
    const double runDof = static_cast<double>(heldoutRuns) - 1;
    const double alpha = falseAlarm / static_cast<double>(std::max<std::size_t>(1, candidates));
    return runDof >= 1 ? boost::math::quantile(boost::math::complement(boost::math::students_t(runDof), alpha))
                       : INFINITY;
}

namespace {
// The two parts of significance, each once: isSignificant and statisticalShortfalls read them.
bool meetsMinimumGain(const VerdictNumbers& c, const VerdictRule& rule) { return c.gain_pct >= rule.minimumGain_pct; }
bool passesRunTest(const VerdictNumbers& c, const VerdictRule& rule) { return c.t > rule.tCritical; }
}  // namespace

bool isSignificant(const VerdictNumbers& c, const VerdictRule& rule) {
    return meetsMinimumGain(c, rule) && passesRunTest(c, rule);
}

Verdict chooseVerdict(double baseCriterion, const std::vector<VerdictNumbers>& candidates, const VerdictRule& rule) {
    Verdict v;
    for (const VerdictNumbers& c : candidates) v.significant.push_back(isSignificant(c, rule));
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const double criterion = candidates[i].criterion;
        if (criterion < baseCriterion && v.significant[i] && candidates[i].physical && (!v.cause || criterion < candidates[*v.cause].criterion))
            v.cause = i;
        if (!v.best || criterion < candidates[*v.best].criterion) v.best = i;
    }
    return v;
}

std::vector<std::string> statisticalShortfalls(const VerdictNumbers& c, const VerdictRule& rule, double baseCriterion) {
    std::vector<std::string> out;
    if (!meetsMinimumGain(c, rule))
        out.push_back("its held-out gain " + numberText(c.gain_pct) + " % is below the minimum " +
                      numberText(rule.minimumGain_pct) + " %");
    if (!passesRunTest(c, rule))
        out.push_back("not significant run by run: t = " + numberText(c.t) + " is not above t_critical " +
                      numberText(rule.tCritical));
    if (!(c.criterion < baseCriterion))
        out.push_back("its BIC " + criterionText(c.criterion) + " is not below the base model's " +
                      criterionText(baseCriterion));
    return out;
}

}  // namespace forkbench

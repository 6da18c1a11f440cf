#include "diagnosis/heldout_comparison.h"
#include "common/errors.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace forkbench {

MeanAndError meanAndStandardError(const std::vector<double>& x) {
    if (x.empty()) throw InputError("mean and standard error of no values");
    MeanAndError m;
    for (double v : x) m.mean += v;
    m.mean /= static_cast<double>(x.size());
    if (x.size() < 2) {
        m.standardError = std::numeric_limits<double>::infinity();
        return m;
    }
    double var = 0;
    for (double v : x) var += (v - m.mean) * (v - m.mean);
    m.standardError = std::sqrt(var / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
    return m;
}

HeldoutRunComparison compareHeldoutRuns(const std::vector<double>& baseMs, const std::vector<double>& candidateMs) {
    if (baseMs.empty() || baseMs.size() != candidateMs.size()) {
        std::ostringstream msg;
        msg << "held-out comparison: " << baseMs.size() << " base and " << candidateMs.size()
            << " candidate runs; one or more of each, the same runs, needed";
        throw InputError(msg.str());
    }
    std::vector<double> gain, reduction;
    for (std::size_t r = 0; r < baseMs.size(); ++r) {
        if (!(baseMs[r] > 0)) {
            std::ostringstream msg;
            msg << "held-out comparison: run " << r << " has a base mean square of " << baseMs[r] << ", positive expected";
            throw InputError(msg.str());
        }
        gain.push_back(100.0 * (1.0 - std::sqrt(candidateMs[r] / baseMs[r])));
        reduction.push_back(baseMs[r] - candidateMs[r]);
    }
    HeldoutRunComparison c;
    c.gain_pct = meanAndStandardError(gain);
    c.reduction = meanAndStandardError(reduction);
    // Identical reductions in every run: no scatter, the sign decides.
    c.t = c.reduction.standardError > 0 ? c.reduction.mean / c.reduction.standardError
                                        : (c.reduction.mean > 0 ? std::numeric_limits<double>::infinity() : 0.0);
    return c;
}

}  // namespace forkbench

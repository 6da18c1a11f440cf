#include "loads/fatigue_damage.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace forkbench {

namespace {
void requirePositive(double value, const std::string& what) {
    if (!std::isfinite(value) || value <= 0)
        throw InputError(what + " must be a positive finite number, got " + formatNumber(value));
}
}  // namespace

namespace {
/// x^p with the choice between repeated multiplication and std::pow made once per exponent.
class Power {
public:
    explicit Power(double p)
        : p_(p), whole_(p >= 1 && p <= 64 && p == std::floor(p) ? static_cast<unsigned>(p) : 0u) {}
    double operator()(double x) const {
        if (whole_ == 0) return std::pow(x, p_);
        double result = 1.0, base = x;
        for (unsigned n = whole_; n > 0; n >>= 1u) {
            if (n & 1u) result *= base;
            base *= base;
        }
        return result;
    }

private:
    double p_;
    unsigned whole_;
};
}  // namespace

double raiseToPower(double x, double p) { return Power(p)(x); }

double calcDamageEquivalentLoad(const std::vector<Cycle>& cycles, double exponent,
                                double equivalentCycles) {
    requirePositive(exponent, "S-N exponent m");
    requirePositive(equivalentCycles, "equivalent cycle count n_eq");
    double largest = 0;
    for (const Cycle& c : cycles) largest = std::max(largest, c.range);
    if (largest == 0) return 0.0;
    const double inverse = 1.0 / largest;
    const Power power(exponent);
    double sum = 0;
    for (const Cycle& c : cycles) sum += c.count * power(c.range * inverse);
    return largest * std::pow(sum / equivalentCycles, 1.0 / exponent);
}

BasquinCurve::BasquinCurve(double referenceRange, double referenceCycles, double exponent)
    : referenceRange_(referenceRange), referenceCycles_(referenceCycles), exponent_(exponent) {
    requirePositive(referenceRange, "Basquin reference range S_REF");
    requirePositive(referenceCycles, "Basquin reference cycles N_REF");
    requirePositive(exponent, "Basquin exponent K");
}

double BasquinCurve::calcCyclesToFailure(double range) const {
    if (range <= 0) return std::numeric_limits<double>::infinity();
    return referenceCycles_ / raiseToPower(range / referenceRange_, exponent_);
}

double calcMinerDamage(const std::vector<Cycle>& cycles, const BasquinCurve& curve) {
    const double inverseRange = 1.0 / curve.referenceRange();
    const Power power(curve.exponent());
    double sum = 0;
    for (const Cycle& c : cycles) sum += c.count * power(c.range * inverseRange);
    return sum / curve.referenceCycles();
}

}  // namespace forkbench

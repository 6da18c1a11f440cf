#include "diagnosis/diagnosis_physics_checks.h"
#include "diagnosis/diagnosis_settings.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

bool PhysicsChecks::pass() const {
    return signature.fell() && absorbing.empty() && (!control.available || control.beaten);
}

std::vector<std::string> PhysicsChecks::reasons() const {
    std::vector<std::string> out;
    if (!signature.evaluated)
        out.push_back("its signature could not be evaluated on this dataset");
    else if (!signature.fell())
        out.push_back("its signature's held-out residual does not fall (" + numberText(signature.baseRms) + " -> " +
                      numberText(signature.candidateRms) + " m/s^2)");
    for (const AbsorbingFinding& a : absorbing)
        out.push_back("absorbing: " + a.parameter + " fitted at " + numberText(a.value) + ", within " +
                      numberText(100 * a.distanceFraction) + " % of its range of the bound " + numberText(a.bound) +
                      " opposite its neutral " + numberText(a.neutral));
    if (control.available && !control.beaten)
        out.push_back("does not beat its control " + control.id + " (held-out " + numberText(control.controlHeldoutRms) +
                      " m/s^2 with as many free base terms)");
    return out;
}

std::vector<AbsorbingFinding> findAbsorbing(const CandidateModel& model, const std::vector<double>& fitted,
                                            const std::vector<std::string>& effectParameters) {
    std::vector<AbsorbingFinding> out;
    const std::vector<double> z = model.toOptimiser(fitted);
    const std::vector<double> lower = model.lowerBounds(), upper = model.upperBounds();
    for (std::size_t i = 0; i < model.parameters().size(); ++i) {
        const DiagnosisParameter& p = model.parameters()[i];
        if (!p.extension ||
            std::find(effectParameters.begin(), effectParameters.end(), p.key) == effectParameters.end())
            continue;
        const double range = upper[i] - lower[i];
        if (!(range > 0)) continue;
        // The neutral value is the coordinates' origin (z = 0): the opposite bound is the
        // farther one.
        const bool upperOpposite = std::abs(upper[i]) >= std::abs(lower[i]);
        const double zBound = upperOpposite ? upper[i] : lower[i];
        const double fraction = std::abs(z[i] - zBound) / range;
        if (fraction <= kAbsorbingFraction)
            out.push_back({p.name, fitted[i], p.initial, upperOpposite ? p.upper : p.lower, fraction});
    }
    return out;
}

}  // namespace forkbench

#pragma once
/// The checks a candidate must pass besides the held-out criterion, so that it is named for
/// showing its own physics and not for absorbing a base-model error (docs/design.md):
///
///   signature  the held-out residual inside its declared signature (diagnosis_signature.h)
///              falls against the base model's;
///   absorbing  no parameter that carries its effect is fitted within absorbingFraction of
///              its optimiser range of the bound opposite its neutral value (a play at its
///              widest, a stiffness at its soft end): there the extension is no longer the
///              small, physical change it names but a new degree of freedom soaking up an
///              error of the base model;
///   control    its held-out residual is below its control's, the base model with as many
///              extra free base terms (diagnosis_control.h).
#include "diagnosis/diagnosis_candidate.h"

#include <string>
#include <vector>

namespace forkbench {

struct SignatureCheck {
    bool evaluated = false;
    double baseRms = 0, candidateRms = 0;  ///< held-out, inside the signature, m/s^2
    double gain_pct = 0;
    bool fell() const { return evaluated && candidateRms < baseRms; }
};

struct AbsorbingFinding {
    std::string parameter;
    double value = 0, neutral = 0, bound = 0;
    double distanceFraction = 0;  ///< |z - z_bound| / (z_upper - z_lower)
};

struct ControlCheck {
    bool available = false;         ///< a control with the candidate's k was fitted
    std::string id;                 ///< "control_<k>"
    double controlHeldoutRms = 0;   ///< m/s^2
    bool beaten = false;
};

struct PhysicsChecks {
    SignatureCheck signature;
    std::vector<AbsorbingFinding> absorbing;
    ControlCheck control;
    /// Signature fell, nothing absorbing, control beaten (or none could be built).
    bool pass() const;
    /// Why it fails, one line per failed check (empty when it passes).
    std::vector<std::string> reasons() const;
};

/// The held-out gain inside its signature a named cause should reach [%]: a reported
/// target, not part of the verdict rule (the rule asks only that it falls).
inline constexpr double kSignatureGainTarget_pct = 30.0;

/// The fraction of an optimiser range within which a parameter counts as at its bound.
inline constexpr double kAbsorbingFraction = 0.02;

/// The effect parameters of `model` (by the extension's key) fitted at `fitted` within
/// kAbsorbingFraction of the bound opposite their neutral value (the model's initial value),
/// measured in the model's optimiser coordinates (log ones in ln x).
std::vector<AbsorbingFinding> findAbsorbing(const CandidateModel& model, const std::vector<double>& fitted,
                                            const std::vector<std::string>& effectParameters);

}  // namespace forkbench

#pragma once
/// One model of a diagnosis once fitted: its fit (diagnosis_candidate.h), its record on the
/// whole test with modes, its held-out residuals (the even runs' average and each even run),
/// its symptoms, and the verdict's numbers against the base model.
#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_data.h"
#include "diagnosis/diagnosis_physics_checks.h"
#include "diagnosis/diagnosis_signature.h"
#include "diagnosis/diagnosis_symptoms.h"
#include "diagnosis/diagnosis_verdict.h"
#include "diagnosis/heldout_comparison.h"
#include "measurement/simulation.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

struct Assessment {
    std::string id;  ///< "" for the base model, "control_<k>" for a control
    std::unique_ptr<CandidateModel> model;
    CandidateFit fit;
    SimulationOutcome outcome;     ///< the best point on the whole record, modes included
    BandSplit bands;               ///< of outcome's record (the held-out comparisons)
    std::optional<ResolvedSignature> signature;  ///< a candidate's, resolved on the dataset
    PhysicsChecks checks;          ///< a candidate's signature, absorbing and control checks
    double heldoutMs = 0;          ///< on the even runs' average
    std::vector<double> runMs;     ///< per held-out run
    std::vector<double> heldoutChannelRms;
    std::vector<Symptom> symptoms;
    int k = 0;                     ///< fitted parameters
    double criterion = 0;
    double gain_pct = 0;
    HeldoutRunComparison runs;     ///< against the base model, run by run
    bool significant = false;
    double wall_s = 0;
};

/// Simulates the fitted model on the whole test (with modes) and fills the held-out
/// residuals, the symptoms and k.
void assess(Assessment& a, const DiagnosisData& data);

/// What the verdict reads of a scored model: its criterion, gain, per-run t and whether its
/// physical checks pass.
VerdictNumbers verdictNumbers(const Assessment& a);

}  // namespace forkbench

#pragma once
/// What diagnosis.json says in words and named numbers: the symptoms of the base model and
/// the evidence lines of the verdict (or of why there is none).
#include "diagnosis/diagnosis_assessment.h"
#include "measurement/features.h"

#include <string>
#include <vector>

namespace forkbench {

/// The base model's residual symptoms, the run-to-run scatter, and the base model's feature
/// errors against the measured features (none if they could not be extracted).
std::vector<Symptom> reportedSymptoms(const DiagnosisData& data, const Assessment& base,
                                      const SignalFeatures* measured);

/// For a verdict: its held-out gain, its per-run test, its criterion, the channels it
/// improves most and the base model's symptoms it explains. Without one: the best
/// candidate's numbers (`best`), or that none could be evaluated.
std::vector<std::string> evidenceLines(const DiagnosisData& data, const Assessment& base, const Assessment* verdict,
                                       const Assessment* best, double tCritical, double nEff);

}  // namespace forkbench

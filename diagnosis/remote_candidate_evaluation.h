#pragma once
/// The diagnosis's evaluations on the worker ranks of an MPI job (common/remote_work.h):
/// the base model's, every candidate's and every control's points. The context is the
/// diagnosis's inputs (DiagnosisData::source) with the model's recipe
/// (CandidateModel::recipe) and the step budget; a worker reads the inputs once, builds the
/// model once, and evaluates every point it is sent with evaluateCandidate, bit for bit as
/// rank 0 would have.
#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_data.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

inline constexpr const char* kCandidateEvaluationTask = "diagnosis.evaluation";

/// The evaluation done by a worker rank, or nothing when there is none (no MPI job, or
/// data made in memory): the caller then evaluates here.
std::optional<Evaluation> evaluateOnWorkerRank(const CandidateModel& model, const DiagnosisData& data,
                                               const std::vector<double>& physical, long stepBudget);

/// A worker's task: the payload is the point's physical values.
std::string runCandidateEvaluationTask(const std::string& context, const std::string& payload);

}  // namespace forkbench

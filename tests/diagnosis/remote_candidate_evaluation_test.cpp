// A diagnosis evaluation done by a worker rank (diagnosis/remote_candidate_evaluation.h) is
// the local one bit for bit: from the diagnosis's inputs and the model's recipe a worker
// builds the same model (base parameters, warm start, extension) and gets the same
// residuals. The worker's side is called in this process, without MPI.
#include "calibration/remote_evaluation.h"
#include "common/byte_message.h"
#include "common/remote_work.h"
#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_inputs.h"
#include "diagnosis/remote_candidate_evaluation.h"
#include "tests/support/model_dataset.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace forkbench;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(RemoteCandidateEvaluation, TheWorkersEvaluationOfACandidateIsTheLocalOneBitForBit) {
    DiagnosisRunOptions o;
    o.vehicleFile = synthetic::kBundledVehicle;
    o.testFolder = synthetic::kBundledDataset;
    o.fast = true;
    const DiagnosisInputs in = readDiagnosisInputs(o, [](const std::string&) {});
    ASSERT_FALSE(in.data.source.empty());
    const ParameterMap map(diagnosisBaseParameters(true), in.vehicle);
    // A warm start off the file's values and an extension with parameters of its own.
    std::vector<double> warm = map.initialPhysical();
    for (double& x : warm) x *= 1.15;
    const CandidateModel model(in.vehicle, map, warm, "chassis_flex");
    std::vector<double> x = model.initialPhysical();
    x.back() = model.parameters().back().catalogueDefault;
    const long stepBudget = 2000000;
    const Evaluation local = evaluateCandidate(model, in.data, x, stepBudget);
    ASSERT_TRUE(local.ok) << local.failure;

    const std::string context = remoteContext(
        {{"inputs", nlohmann::json::parse(in.data.source)}, {"model", model.recipe()}, {"step_budget", stepBudget}});
    const Evaluation remote =
        decodeEvaluation(runCandidateEvaluationTask(context, ByteWriter().put(x).release()));
    EXPECT_TRUE(remote.ok) << remote.failure;
    EXPECT_TRUE(sameBits(local.objective, remote.objective)) << local.objective << " vs " << remote.objective;
    EXPECT_TRUE(sameBits(local.values.signalResidual, remote.values.signalResidual));
    EXPECT_TRUE(sameBits(local.values.pk1_mps2, remote.values.pk1_mps2));
    EXPECT_EQ(local.steps, remote.steps);
    // Without worker ranks the diagnosis evaluates here.
    EXPECT_FALSE(evaluateOnWorkerRank(model, in.data, x, stepBudget).has_value());
}

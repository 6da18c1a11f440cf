// A calibration's evaluation done by a worker rank (calibration/remote_evaluation.h) is the
// local one bit for bit: the message carries every field exactly, and the problem a worker
// builds from the task's context is the problem rank 0 built. The worker's side is called
// in this process, without MPI: that is the code a worker rank runs.
#include "calibration/calibration_setup.h"
#include "calibration/remote_evaluation.h"
#include "common/byte_message.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/remote_work.h"
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameEvaluation(const Evaluation& a, const Evaluation& b) {
    EXPECT_EQ(a.ok, b.ok);
    EXPECT_EQ(a.failure, b.failure);
    EXPECT_TRUE(sameBits(a.values.pk1_mps2, b.values.pk1_mps2));
    EXPECT_TRUE(sameBits(a.values.pk2_mps2, b.values.pk2_mps2));
    EXPECT_TRUE(sameBits(a.values.pitch_hz, b.values.pitch_hz));
    EXPECT_TRUE(sameBits(a.values.signalResidual, b.values.signalResidual));
    EXPECT_TRUE(sameBits(a.values.bounce_hz, b.values.bounce_hz));
    EXPECT_TRUE(sameBits(a.objective, b.objective));
    ASSERT_EQ(a.constraints.size(), b.constraints.size());
    for (std::size_t i = 0; i < a.constraints.size(); ++i) EXPECT_TRUE(sameBits(a.constraints[i], b.constraints[i]));
    ASSERT_EQ(a.residuals.size(), b.residuals.size());
    for (std::size_t i = 0; i < a.residuals.size(); ++i) EXPECT_TRUE(sameBits(a.residuals[i], b.residuals[i])) << i;
    EXPECT_EQ(a.steps, b.steps);
}

}  // namespace

TEST(RemoteEvaluation, AnEvaluationCrossesAsBytesUnchanged) {
    Evaluation e;
    e.ok = false;
    e.failure = "integration diverged at t = 1.25 s";
    e.values = {41.5, 12.25, std::nan(""), 0.1 + 0.2, 3.7};
    e.objective = 1e-300;
    e.constraints = {-0.5, std::numeric_limits<double>::infinity()};
    e.residuals = {1.0 / 3.0, -0.0, 5e-324};
    e.steps = 123456789012L;
    e.wall_s = 0.75;
    const Evaluation back = decodeEvaluation(encodeEvaluation(e));
    expectSameEvaluation(e, back);
    EXPECT_EQ(back.wall_s, e.wall_s);
}

TEST(RemoteEvaluation, ATruncatedOrLongerMessageIsAnError) {
    Evaluation e;
    e.residuals = {1, 2, 3};
    const std::string bytes = encodeEvaluation(e);
    EXPECT_THROW(decodeEvaluation(bytes.substr(0, bytes.size() - 1)), ComputationError);
    EXPECT_THROW(decodeEvaluation(bytes + "x"), ComputationError);
    // A length field that promises more than the message holds.
    ByteWriter lie;
    lie.put(std::uint64_t{1} << 40);
    ByteReader in(lie.bytes(), "a test message");
    EXPECT_THROW(in.getDoubles(), ComputationError);
}

TEST(RemoteEvaluation, TheWorkersEvaluationOfAPointIsTheLocalOneBitForBit) {
    // The record objective (the default) on the bundled dataset, two unknowns, at a point off
    // the initial values: what a worker rank returns is what rank 0 computes.
    const std::string dir = testing_scratch::freshScratchDir("remote_evaluation", true).string();
    writeFileAtomically(dir + "/spec.json", synthetic::kTwoUnknownSpec);
    CalibrationRunOptions o;
    o.vehicleFile = synthetic::kBundledVehicle;
    o.testFolder = synthetic::kBundledDataset;
    o.specFile = dir + "/spec.json";
    const CalibrationSetup setup = readCalibrationSetup(o);
    std::vector<double> x = setup.problem->map().initialPhysical();
    x[0] *= 1.2;
    x[1] *= 0.7;
    const Evaluation local = setup.problem->evaluate(x);
    ASSERT_TRUE(local.ok) << local.failure;
    ASSERT_FALSE(local.residuals.empty());
    const std::string reply = runCalibrationEvaluationTask(calibrationTaskContext(o), ByteWriter().put(x).release());
    expectSameEvaluation(local, decodeEvaluation(reply));
    fs::remove_all(dir);
}

TEST(RemoteEvaluation, AWorkerInAnotherDirectoryRefusesTheTask) {
    const std::string context = remoteContext({{"vehicle", "vehicle.json"}});
    const fs::path here = fs::current_path();
    const fs::path elsewhere = testing_scratch::freshScratchDir("remote_evaluation_elsewhere", true);
    fs::current_path(elsewhere);
    try {
        readRemoteContext(context);
        ADD_FAILURE() << "a context from another directory was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("same directory"), std::string::npos) << e.what();
    }
    fs::current_path(here);
    EXPECT_EQ(readRemoteContext(context).at("vehicle"), "vehicle.json");
}

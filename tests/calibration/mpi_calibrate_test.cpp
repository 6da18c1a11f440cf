// `calibrate` under mpirun: rank 0 runs the least squares, the Jacobian's columns go to the
// worker ranks, and every result file is the threaded run's, byte for byte.
#include "common/file_output.h"
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"
#include "tests/support/process.h"
#include "tests/support/result_files.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace forkbench;
namespace fs = std::filesystem;

TEST(MpiCalibrate, TheWorkerRanksEvaluateAndEveryFileIsTheThreadedRunsOne) {
#ifndef FORKBENCH_WITH_MPI
    GTEST_SKIP() << "this forkbench is built without MPI (FORKBENCH_MPI=OFF or no MPI found)";
#else
    const std::string dir = testing_scratch::freshScratchDir("mpi_calibrate", true).string();
    // The record objective on the bundled dataset with two unknowns and one iteration: a
    // Jacobian of two columns, the step, the intervals' and identifiability's runs.
    writeFileAtomically(dir + "/spec.json", synthetic::kTwoUnknownSpec);
    const std::vector<std::string> args = {"calibrate", "--vehicle", synthetic::kBundledVehicle, "--test",
                                           synthetic::kBundledDataset, "--spec", dir + "/spec.json", "--max-evals", "3"};
    std::vector<std::string> threaded = args;
    for (const char* a : {"--jobs", "2", "--out"}) threaded.push_back(a);
    threaded.push_back(dir + "/threads");
    const testing_process::Result t = testing_process::runForkbench(threaded, dir + "/threads_run");
    ASSERT_TRUE(t.code == 0 || t.code == 1) << t.err;  // one iteration need not pass the targets

    std::vector<std::string> underMpi = args;
    for (const char* a : {"--jobs", "1", "--out"}) underMpi.push_back(a);
    underMpi.push_back(dir + "/mpi");
    const std::string command = testing_process::mpirunCommand(FORKBENCH_MPIEXEC, 3, underMpi);
    const testing_process::Result m = testing_process::runShellCommand(command);
    EXPECT_EQ(m.code, t.code) << m.out;
    // One summary line: rank 0's.
    std::size_t lines = 0;
    for (std::size_t at = m.out.find("calibrate: lm"); at != std::string::npos; at = m.out.find("calibrate: lm", at + 1))
        ++lines;
    EXPECT_EQ(lines, 1u) << m.out;

    for (const std::string& d : testing_process::resultFileDifferences(dir + "/threads", dir + "/mpi"))
        ADD_FAILURE() << d << " (threaded run against the MPI run)";
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
#endif
}

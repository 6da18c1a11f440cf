// `diagnose` under mpirun: rank 0 runs the fits, the base model's, the candidates' and their
// screenings' evaluations go to the worker ranks, and every result file is the threaded
// run's, byte for byte (minutes: label "long").
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"
#include "tests/support/process.h"
#include "tests/support/result_files.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace forkbench;
namespace fs = std::filesystem;

TEST(MpiDiagnose, TheWorkerRanksEvaluateAndEveryFileIsTheThreadedRunsOne) {
#ifndef FORKBENCH_WITH_MPI
    GTEST_SKIP() << "this forkbench is built without MPI (FORKBENCH_MPI=OFF or no MPI found)";
#else
    const std::string dir = testing_scratch::freshScratchDir("mpi_diagnose", true).string();
    const std::vector<std::string> args = {"diagnose", "--vehicle", synthetic::kBundledVehicle, "--test",
                                           synthetic::kBundledDataset, "--fast", "--max-evals", "4"};
    std::vector<std::string> threaded = args;
    for (const char* a : {"--jobs", "2", "--out"}) threaded.push_back(a);
    threaded.push_back(dir + "/threads");
    const testing_process::Result t = testing_process::runForkbench(threaded, dir + "/threads_run");
    ASSERT_EQ(t.code, 0) << t.err;

    std::vector<std::string> underMpi = args;
    for (const char* a : {"--jobs", "1", "--out"}) underMpi.push_back(a);
    underMpi.push_back(dir + "/mpi");
    const std::string command = testing_process::mpirunCommand(FORKBENCH_MPIEXEC, 3, underMpi);
    const testing_process::Result m = testing_process::runShellCommand(command);
    ASSERT_EQ(m.code, 0) << m.out;

    for (const std::string& d : testing_process::resultFileDifferences(dir + "/threads", dir + "/mpi"))
        ADD_FAILURE() << d << " (threaded run against the MPI run)";
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
#endif
}

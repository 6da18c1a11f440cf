// `forkbench diagnose`: bad input exits 2 with a message naming file and field and writes no
// diagnosis.json.
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "tests/support/process.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace forkbench;
using testing_process::runForkbench;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";
const std::string kDataset = kData + "/tests/traigo80-bump-11kmh";

struct DiagnoseCommand : testing::Test {
    std::string dir = testing_scratch::scratchDir("diagnose_command");
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
};

}  // namespace

TEST_F(DiagnoseCommand, MissingVehicleIsUsageError) {
    const auto r = runForkbench({"diagnose", "--test", kDataset, "--out", dir + "/out"}, dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--vehicle"), std::string::npos) << r.err;
}

TEST_F(DiagnoseCommand, UnknownExcitationIsUsageError) {
    const auto r = runForkbench({"diagnose", "--vehicle", kVehicle, "--test", kDataset, "--out", dir + "/out",
                                 "--excitation", "road"},
                                dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/diagnosis.json"));
}

TEST_F(DiagnoseCommand, MissingDatasetExitsTwoNamingTheFile) {
    const auto r =
        runForkbench({"diagnose", "--vehicle", kVehicle, "--test", dir + "/nothing", "--out", dir + "/out"}, dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(dir + "/nothing"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/diagnosis.json"));
}

TEST_F(DiagnoseCommand, DatasetWithOneRunExitsTwo) {
    // The bundled dataset reduced to one run: nothing could be held out of the fit.
    const std::string data = dir + "/one-run";
    std::filesystem::create_directories(data + "/runs");
    nlohmann::json test = readJsonFile(kDataset + "/test.json");
    test["runs"] = 1;
    writeJsonFile(data + "/test.json", test);
    std::filesystem::copy_file(kDataset + "/average.csv", data + "/average.csv");
    std::filesystem::copy_file(kDataset + "/runs/run_01.csv", data + "/runs/run_01.csv");
    const auto r =
        runForkbench({"diagnose", "--vehicle", kVehicle, "--test", data, "--out", dir + "/out", "--fast"}, dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("at least two"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/diagnosis.json"));
}

TEST_F(DiagnoseCommand, ZeroMaxEvalsIsUsageError) {
    const auto r = runForkbench({"diagnose", "--vehicle", kVehicle, "--test", kDataset, "--out", dir + "/out",
                                 "--max-evals", "0"},
                                dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
}

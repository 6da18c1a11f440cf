// `forkbench calibrate` rejects bad input with exit code 2 and a message naming file and field,
// before any simulation.
#include "common/file_output.h"
#include "tests/support/process.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace forkbench;
using testing_process::runForkbench;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;

struct CalibrateCommand : testing::Test {
    std::string dir = testing_scratch::scratchDir("calibrate_command");
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    testing_process::Result calibrateWithSpec(const std::string& spec) {
        writeFileAtomically(dir + "/spec.json", spec);
        return runForkbench({"calibrate", "--vehicle", kData + "/vehicles/traigo80/vehicle.json", "--test",
                             kData + "/tests/traigo80-bump-11kmh", "--out", dir + "/out", "--spec", dir + "/spec.json"},
                            dir + "/run");
    }
};

}  // namespace

TEST_F(CalibrateCommand, LowerAboveUpperExitsTwoNamingFileAndField) {
    const auto r = calibrateWithSpec(
        R"({"parameters": [{"name": "contact.front.ground.K", "lower": 9e6, "upper": 2e6}]})");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(dir + "/spec.json: parameters[0].lower"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("greater than upper"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/calibration.json"));
}

TEST_F(CalibrateCommand, UnknownParameterExitsTwo) {
    const auto r = calibrateWithSpec(
        R"({"parameters": [{"name": "hub.front.Kzz", "lower_factor": 0.5, "upper_factor": 2}]})");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("spec.json: parameters[0].name: unknown parameter \"hub.front.Kzz\""), std::string::npos)
        << r.err;
}

TEST_F(CalibrateCommand, UnknownKeyExitsTwo) {
    const auto r = calibrateWithSpec(
        R"({"parameters": [{"name": "hub.front.Ktz", "lower_factor": 0.5, "upper_factor": 2, "scaling": "log"}]})");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("spec.json: parameters[0].scaling: unknown field"), std::string::npos) << r.err;
}

TEST_F(CalibrateCommand, BoundsThatExcludeTheVehiclesValueExitTwo) {
    const auto r = calibrateWithSpec(R"({"parameters": [{"name": "hub.rear.Ktz", "lower": 1e8, "upper": 2e8}]})");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("outside the bounds"), std::string::npos) << r.err;
}

TEST_F(CalibrateCommand, BadOptionsExitTwo) {
    const std::string v = kData + "/vehicles/traigo80/vehicle.json", t = kData + "/tests/traigo80-bump-11kmh";
    EXPECT_EQ(runForkbench({"calibrate", "--vehicle", v, "--test", t, "--algorithm", "simplex"}, dir + "/a").code, 2);
    EXPECT_EQ(runForkbench({"calibrate", "--vehicle", v, "--test", t, "--objective", "rms"}, dir + "/b").code, 2);
    EXPECT_EQ(runForkbench({"calibrate", "--vehicle", v, "--test", t, "--jobs", "0"}, dir + "/c").code, 2);
    // The record objective is a least-squares problem (lm); lm solves nothing else.
    const auto cobylaOnRecord = runForkbench({"calibrate", "--vehicle", v, "--test", t, "--algorithm", "cobyla"}, dir + "/e");
    EXPECT_EQ(cobylaOnRecord.code, 2);
    EXPECT_NE(cobylaOnRecord.err.find("use lm"), std::string::npos) << cobylaOnRecord.err;
    EXPECT_EQ(runForkbench({"calibrate", "--vehicle", v, "--test", t, "--algorithm", "lm", "--objective", "published"},
                           dir + "/f").code,
              2);
    const auto help = runForkbench({"calibrate", "--help"}, dir + "/d");
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("--resume"), std::string::npos);
    EXPECT_NE(help.out.find("damped-sine fit"), std::string::npos);
}

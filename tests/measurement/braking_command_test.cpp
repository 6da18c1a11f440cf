// The braking test from the command line: `simulate` runs a test.json of kind "braking"
// and writes its motion beside the usual files; commands defined on the bump test refuse it
// with exit 2, naming test.json's kind, before anything runs.
#include "common/json_input.h"
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"
#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace forkbench;

namespace {
const std::string kBrakingTest = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-braking-16kmh-raised-load";
}  // namespace

TEST(BrakingCommand, SimulateWritesTheMotionAndTheBrakingFigures) {
    const std::string dir = testing_scratch::scratchDir("braking_simulate");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto r = testing_process::runForkbench(
        {"simulate", "--vehicle", synthetic::kBundledVehicle, "--test", kBrakingTest, "--out", dir + "/out"}, dir + "/run");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"channels.csv", "loads.csv", "motion.csv", "summary.json", "timing.json"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + f)) << f;
    const nlohmann::json s = readJsonFile(dir + "/out/summary.json");
    EXPECT_EQ(s.at("kind"), "braking");
    EXPECT_EQ(s.at("payload_kg"), 4000.0);
    const nlohmann::json& b = s.at("braking");
    EXPECT_NEAR(b.at("speed_at_brake_mps").get<double>(), 16.0 / 3.6, 1e-3);
    EXPECT_TRUE(b.at("stop_time_s").is_number());
    // The front hubs carry the braking: far more fore-aft force than the free-rolling rear.
    EXPECT_GT(b.at("peak_hub_Fx_N").at("FL").get<double>(), 10 * b.at("peak_hub_Fx_N").at("RL").get<double>());
    EXPECT_NE(r.out.find("stops at"), std::string::npos) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(BrakingCommand, CalibrateRefusesABrakingTestNamingItsKind) {
    const std::string dir = testing_scratch::scratchDir("braking_calibrate");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto r = testing_process::runForkbench(
        {"calibrate", "--vehicle", synthetic::kBundledVehicle, "--test", kBrakingTest, "--out", dir + "/out"}, dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("test.json: kind: \"braking\" is not a bump test"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/calibration.json"));
    std::filesystem::remove_all(dir);
}

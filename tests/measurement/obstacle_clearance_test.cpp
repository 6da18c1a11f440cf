// An obstacle at least as tall as a tyre's radius cannot be climbed: the vehicle and test.json
// do not fit together, exit code 2 naming test.json's obstacle.height_m, before any simulation.
#include "measurement/obstacle_clearance.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/support/process.h"
#include "tests/support/model_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace forkbench;

namespace {
// The Traigo 80's tyres (vehicle.json): 0.4115 m, the front duals and the rear singles alike.
const double kTyreRadius_m = 0.4115;
}  // namespace

TEST(ObstacleClearance, ObstacleBelowEveryTyreRadiusPasses) {
    const VehicleSpec vehicle = readVehicleSpec(synthetic::kBundledVehicle);
    TestDefinition test = readTestDefinition(synthetic::kBundledDataset);
    test.obstacle.height_m = 0.99 * kTyreRadius_m;
    EXPECT_NO_THROW(checkObstacleBelowTyreRadii(vehicle, test));
}

TEST(ObstacleClearance, ObstacleAsTallAsTheTyreRadiusNamesFieldValueAndTyre) {
    const VehicleSpec vehicle = readVehicleSpec(synthetic::kBundledVehicle);
    TestDefinition test = readTestDefinition(synthetic::kBundledDataset);
    test.obstacle.height_m = kTyreRadius_m;
    try {
        checkObstacleBelowTyreRadii(vehicle, test);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("test.json: obstacle.height_m: value 0.4115 m is not below the radius 0.4115 m"),
                  std::string::npos) << m;
        EXPECT_NE(m.find("vehicle.json"), std::string::npos) << m;
    }
}

TEST(ObstacleClearance, SimulateExitsTwoAndWritesNothing) {
    const std::string dir = testing_scratch::scratchDir("obstacle_clearance");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/test");
    nlohmann::json t = readJsonFile(synthetic::kBundledDataset + "/test.json");
    t["obstacle"]["height_m"] = 0.5;
    writeJsonFile(dir + "/test/test.json", t);
    const auto r = testing_process::runForkbench(
        {"simulate", "--vehicle", synthetic::kBundledVehicle, "--test", dir + "/test", "--out", dir + "/out"}, dir + "/run");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(dir + "/test/test.json: obstacle.height_m: value 0.5 m"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/channels.csv"));
    std::filesystem::remove_all(dir);
}

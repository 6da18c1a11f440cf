// The development datasets of the independent reference model (data/tests/refbench-dev: not
// made by forkbench, each with its truth.json): the flow of the main job, calibrate (record
// objective) and then diagnose the calibrated vehicle, must name the hidden effect, and
// "none" where there is none. They are development data: the thresholds are not tuned to
// them (the project is judged on others made the same way). Tens of minutes: label "long".
#include "common/json_input.h"
#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

using namespace forkbench;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";

void expectTruth(const std::string& name) {
    const std::string dataset = kData + "/tests/refbench-dev/" + name;
    const std::string truth = readJsonFile(dataset + "/truth.json")["effect"].get<std::string>();
    const std::string dir = testing::TempDir() + "/forkbench_refbench_" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto cal = testing_process::runForkbench(
        {"calibrate", "--vehicle", kVehicle, "--test", dataset, "--out", dir + "/calibrate", "--jobs", "2"}, dir + "/calibrate_log");
    // Exit 1 is a calibration that ran and reports a failed target: its vehicle file stands.
    ASSERT_TRUE(cal.code == 0 || cal.code == 1) << cal.err;
    ASSERT_TRUE(std::filesystem::exists(dir + "/calibrate/vehicle.calibrated.json")) << cal.err;
    const auto diag = testing_process::runForkbench({"diagnose", "--vehicle", dir + "/calibrate/vehicle.calibrated.json",
                                                     "--test", dataset, "--out", dir + "/diagnose", "--fast", "--jobs",
                                                     "2"},
                                                    dir + "/diagnose_log");
    ASSERT_EQ(diag.code, 0) << diag.err;
    const nlohmann::json d = readJsonFile(dir + "/diagnose/diagnosis.json");
    std::cout << name << ": " << diag.out << d["verdict"].dump() << "\n";
    for (const auto& c : d["candidates"])
        std::cout << "  " << c["id"] << " gain " << c["heldout_residual_gain_pct"] << " % signature "
                  << (c["signature"].is_object() ? c["signature"]["heldout_gain_pct"].dump() : "-") << " physical "
                  << c["physical"] << " " << c["rejected_because"].dump() << "\n";
    EXPECT_TRUE(d["base_vehicle"]["from_calibration"].get<bool>());
    EXPECT_EQ(d["verdict"]["cause"].get<std::string>(), truth) << d["verdict"].dump(1);
    if (truth != "none" && d["verdict"]["signature_gain_pct"].is_number())  // null when none was named
        EXPECT_GT(d["verdict"]["signature_gain_pct"].get<double>(), 0.0);
    if (!std::getenv("FORKBENCH_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(dir);
}

}  // namespace

TEST(RefbenchDev, None) { expectTruth("none"); }
TEST(RefbenchDev, RearBacklash) { expectTruth("rear_backlash"); }
TEST(RefbenchDev, BatteryRattle) { expectTruth("battery_rattle"); }

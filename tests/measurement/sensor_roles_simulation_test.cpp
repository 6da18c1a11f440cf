// Sensors and their roles come from the data: a sensor mounted tilted on its body reads along
// its own axes, and a three-wheeler's one rear sensor carries the rear axle's role in the
// simulated test's features.
#include "measurement/simulation.h"
#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "tests/scratch_dir.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;
}

TEST(SensorAxes, ATiltedSensorReadsTheRotatedSpecificForce) {
    // A second accelerometer where CH sits, tilted 30 deg nose-down about the truck's y axis:
    // its axes are x' = (cos a, 0, -sin a), z' = (sin a, 0, cos a) in the truck's, so it must
    // read ax' = cos a ax - sin a az and az' = sin a ax + cos a az of the untilted one at
    // every sample (the rig's low-pass is linear, so after it too).
    VehicleSpec v = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    TestDefinition test = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    test.record_length_s = 2.4;  // through both impacts and the pk2 window the features need
    const double a = 30.0 * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a);
    SensorSpec tilted;
    for (const auto& sensor : v.sensors)
        if (sensor.name == "CH") tilted = sensor;
    ASSERT_EQ(tilted.name, "CH");
    tilted.name = "CT";
    tilted.x_axis = {c, 0, -s};
    tilted.z_axis = {s, 0, c};
    v.sensors.push_back(tilted);
    SimulationOptions options;
    options.computeModes = false;
    const SimulationOutcome o = simulateBumpTest(v, test, options);
    const auto& ax = o.run.channels.get("CH_ax").values;
    const auto& az = o.run.channels.get("CH_az").values;
    const auto& tx = o.run.channels.get("CT_ax").values;
    const auto& tz = o.run.channels.get("CT_az").values;
    ASSERT_EQ(tx.size(), ax.size());
    double largest = 0;
    for (std::size_t k = 0; k < ax.size(); ++k) {
        largest = std::max(largest, std::abs(az[k]));
        EXPECT_NEAR(tx[k], c * ax[k] - s * az[k], 1e-9 * (1 + std::abs(az[k]))) << k;
        EXPECT_NEAR(tz[k], s * ax[k] + c * az[k], 1e-9 * (1 + std::abs(az[k]))) << k;
    }
    EXPECT_GT(largest, 1.0);  // the impact is in the record: the check is not on zeros
}

TEST(SensorAxes, AxesThatAreNotUnitOrNotAtRightAnglesAreInputErrors) {
    // The three-wheeler's file (no meshes, so it reads from anywhere) with one sensor's axes
    // spoilt: the reader names the field and the figure.
    const nlohmann::json base = readVehicleJsonInlined(kData + "/vehicles/mevea-2t/vehicle.json");
    struct Case {
        nlohmann::json x, z;
        const char* field;
        const char* says;
    };
    const Case cases[] = {{{1, 0, 0.1}, {0, 0, 1}, "x_axis", "unit vector"},
                          {{1, 0, 0}, {0.6, 0, 0.8}, "z_axis", "right angles"}};
    const std::string dir = testing_scratch::scratchDir("sensor_axes_bad");
    std::filesystem::create_directories(dir);
    for (const Case& c : cases) {
        nlohmann::json v = base;
        v["sensors"][0]["x_axis"] = c.x;
        v["sensors"][0]["z_axis"] = c.z;
        const std::string file = dir + "/vehicle.json";
        std::ofstream(file) << v.dump(2);
        try {
            readVehicleSpec(file);
            ADD_FAILURE() << c.field << ": accepted";
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
            EXPECT_NE(msg.find(c.says), std::string::npos) << msg;
            EXPECT_NE(msg.find("vehicle.json"), std::string::npos) << msg;
        }
    }
    // The axes given explicitly as the defaults read as before.
    nlohmann::json v = base;
    v["sensors"][0]["x_axis"] = {1, 0, 0};
    v["sensors"][0]["z_axis"] = {0, 0, 1};
    std::ofstream(dir + "/vehicle.json") << v.dump(2);
    EXPECT_EQ(readVehicleSpec(dir + "/vehicle.json").sensors[0].z_axis, (Vec3d{0, 0, 1}));
}

TEST(SensorRoles, TheThreeWheelersOneRearSensorCarriesTheRearAxle) {
    const VehicleSpec v = readVehicleSpec(kData + "/vehicles/mevea-2t/vehicle.json");
    const TestDefinition test = readTestDefinition(kData + "/tests/mevea-2t-bump");
    ASSERT_EQ(test.rear_sensors, (std::vector<std::string>{"R"}));
    SimulationOptions options;
    options.computeModes = false;
    options.identifyPitchSignal = true;
    const SimulationOutcome o = simulateBumpTest(v, test, options);
    EXPECT_NE(o.run.channels.find("R_az"), nullptr);
    EXPECT_EQ(o.run.channels.find("RL_az"), nullptr);
    // The body lines are identified on FL/FR against R; the pk1 peak is on the reference.
    EXPECT_TRUE(o.pitchSignalError.empty()) << o.pitchSignalError;
    EXPECT_GT(o.pk1.value_mps2, 0.0);
    EXPECT_GE(o.pk1.time_s, o.windows.pk1Begin_s);
}

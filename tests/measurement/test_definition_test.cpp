#include "common/errors.h"
#include "common/test_definition.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace forkbench;

namespace {

const char* kValidJson = R"({
  "name": "bump",
  "description": "ignored descriptive text",
  "sample_rate_hz": 2000,
  "lowpass_hz": 400,
  "speed_kmh": 11.0,
  "obstacle": {"shape": "trapezoid", "height_m": 0.033, "top_width_m": 0.20,
               "ramp_width_m": 0.05, "x_position_m": 2.45, "material": "steel"},
  "front_impact_time_s": 0.75,
  "record_length_s": 5.0,
  "sensors": ["FL", "FR", "RL", "RR", "CH", "SE"],
  "channels": ["FL_ax", "FL_az", "FR_ax", "FR_az", "RL_ax", "RL_az", "RR_ax", "RR_az",
               "CH_ax", "CH_az", "SE_ax", "SE_az"],
  "units": "m/s^2",
  "runs": 15
})";

/// A fresh folder holding only test.json with `text`.
std::string writeTestFolder(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::path(testing_scratch::scratchDir("td_" + name));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "test.json") << text;
    return dir.string();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    return text;
}

std::string readError(const std::string& folder) {
    try {
        readTestDefinition(folder);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(TestDefinition, ReadsEveryFieldAndIgnoresDescriptiveOnes) {
    const TestDefinition t = readTestDefinition(writeTestFolder("valid", kValidJson));
    EXPECT_EQ(t.name, "bump");
    EXPECT_DOUBLE_EQ(t.sample_rate_hz, 2000);
    EXPECT_DOUBLE_EQ(t.lowpass_hz, 400);
    EXPECT_DOUBLE_EQ(t.speed_kmh, 11.0);
    EXPECT_NEAR(t.speed_mps(), 11.0 / 3.6, 1e-12);
    EXPECT_EQ(t.obstacle.shape, ObstacleShape::Trapezoid);
    EXPECT_DOUBLE_EQ(t.obstacle.height_m, 0.033);
    EXPECT_DOUBLE_EQ(t.obstacle.top_width_m, 0.20);
    EXPECT_DOUBLE_EQ(t.obstacle.ramp_width_m, 0.05);
    EXPECT_DOUBLE_EQ(t.obstacle.x_position_m, 2.45);
    EXPECT_DOUBLE_EQ(t.front_impact_time_s, 0.75);
    EXPECT_DOUBLE_EQ(t.record_length_s, 5.0);
    EXPECT_EQ(t.sampleCount(), 10000u);
    ASSERT_EQ(t.sensors.size(), 6u);
    EXPECT_EQ(t.sensors[5], "SE");
    EXPECT_EQ(t.runs, 15);
    ASSERT_EQ(t.channels.size(), 12u);
    EXPECT_EQ(t.channels[1], "FL_az");
}

TEST(TestDefinition, OptionalFieldsMayBeAbsentAndNameDefaultsToFolder) {
    std::string text = replaced(kValidJson, R"("name": "bump",)", "");
    text = replaced(text, R"(,
  "units": "m/s^2",
  "runs": 15)", "");
    const std::string folder = writeTestFolder("minimal", text);
    const TestDefinition t = readTestDefinition(folder + "/");
    // Without "name" the dataset is named after its folder.
    EXPECT_EQ(t.name, std::filesystem::path(folder).filename().string());
    EXPECT_EQ(t.runs, -1);
    EXPECT_EQ(t.channels.size(), 12u);
}

TEST(TestDefinition, MissingRequiredFieldNamesFileAndField) {
    const std::string msg =
        readError(writeTestFolder("missing", replaced(kValidJson, R"("speed_kmh": 11.0,)", "")));
    EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("speed_kmh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(TestDefinition, MissingObstacleFieldNamesTheNestedField) {
    const std::string msg = readError(
        writeTestFolder("missing_height", replaced(kValidJson, R"("height_m": 0.033,)", "")));
    EXPECT_NE(msg.find("obstacle.height_m"), std::string::npos) << msg;
}

TEST(TestDefinition, UnitOtherThanMetresPerSecondSquaredIsRejected) {
    const std::string msg = readError(
        writeTestFolder("units", replaced(kValidJson, R"("units": "m/s^2")", R"("units": "g")")));
    EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("units"), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"g\""), std::string::npos) << msg;
}

TEST(TestDefinition, LowpassAtOrAboveNyquistIsRejectedQuotingTheValue) {
    const std::string msg = readError(
        writeTestFolder("nyquist", replaced(kValidJson, R"("lowpass_hz": 400)", R"("lowpass_hz": 1000)")));
    EXPECT_NE(msg.find("lowpass_hz"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Nyquist"), std::string::npos) << msg;
}

TEST(TestDefinition, ImpactOutsideTheRecordIsRejected) {
    const std::string msg = readError(writeTestFolder(
        "impact", replaced(kValidJson, R"("front_impact_time_s": 0.75)", R"("front_impact_time_s": 5.5)")));
    EXPECT_NE(msg.find("front_impact_time_s"), std::string::npos) << msg;
    EXPECT_NE(msg.find("5.5"), std::string::npos) << msg;
}

TEST(TestDefinition, OnlyTrapezoidObstaclesAreKnown) {
    const std::string msg = readError(writeTestFolder(
        "shape", replaced(kValidJson, R"("shape": "trapezoid")", R"("shape": "cylinder")")));
    EXPECT_NE(msg.find("obstacle.shape"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cylinder"), std::string::npos) << msg;
}

TEST(TestDefinition, NonPositiveRatesAndSpeedsAreRejected) {
    EXPECT_NE(readError(writeTestFolder("rate", replaced(kValidJson, R"("sample_rate_hz": 2000)",
                                                         R"("sample_rate_hz": 0)")))
                  .find("sample_rate_hz"),
              std::string::npos);
    EXPECT_NE(readError(writeTestFolder("speed", replaced(kValidJson, R"("speed_kmh": 11.0)",
                                                          R"("speed_kmh": -3)")))
                  .find("speed_kmh"),
              std::string::npos);
}

TEST(TestDefinition, ChannelOfUndeclaredSensorIsRejected) {
    const std::string msg = readError(writeTestFolder(
        "channels", replaced(kValidJson, R"("SE_az"])", R"("SE_az", "XX_az"])")));
    EXPECT_NE(msg.find("channels[12]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("XX_az"), std::string::npos) << msg;
}

TEST(TestDefinition, SensorWithoutItsZChannelIsRejected) {
    const std::string msg = readError(writeTestFolder(
        "noz", replaced(kValidJson, R"("SE_ax", "SE_az"])", R"("SE_ax"])")));
    EXPECT_NE(msg.find("SE_az"), std::string::npos) << msg;
}

TEST(TestDefinition, RunsMustBeAPositiveInteger) {
    const std::string msg =
        readError(writeTestFolder("runs", replaced(kValidJson, R"("runs": 15)", R"("runs": 2.5)")));
    EXPECT_NE(msg.find("runs"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2.5"), std::string::npos) << msg;
}

TEST(TestDefinition, MissingFileNamesIt) {
    const auto dir = std::filesystem::path(testing_scratch::scratchDir("td_nofile"));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string msg = readError(dir.string());
    EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
}

TEST(TestDefinition, BundledDatasetReads) {
    const TestDefinition t = readTestDefinition(std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh");
    EXPECT_EQ(t.name, "traigo80-bump-11kmh");
    EXPECT_EQ(t.sampleCount(), 10000u);
    EXPECT_EQ(t.runs, 15);
    EXPECT_EQ(t.sensors.size(), 6u);
}

// --- Channel roles: reference channel, hub sensors per axle, chassis and cabin sensors ---

TEST(TestDefinitionRoles, DefaultsAreTheStudysChannels) {
    const TestDefinition t = readTestDefinition(writeTestFolder("roles_default", kValidJson));
    EXPECT_EQ(t.reference_channel, "FL_az");
    EXPECT_EQ(t.front_sensors, (std::vector<std::string>{"FL", "FR"}));
    EXPECT_EQ(t.rear_sensors, (std::vector<std::string>{"RL", "RR"}));
    EXPECT_EQ(t.chassis_sensor, "CH");
    EXPECT_EQ(t.cabin_sensor, "SE");
    EXPECT_TRUE(t.isHubVertical("RR_az"));
    EXPECT_FALSE(t.isHubVertical("CH_az"));
    EXPECT_FALSE(t.isHubVertical("FL_ax"));
    EXPECT_EQ(t.rearReferenceChannel(), "RL_az");
}

TEST(TestDefinitionRoles, AThreeWheelerNamesItsOneRearSensor) {
    std::string text = replaced(kValidJson, R"("sensors": ["FL", "FR", "RL", "RR", "CH", "SE"])",
                                R"("sensors": ["FL", "FR", "R", "BODY"], "rear_sensors": ["R"],
                                   "chassis_sensor": "BODY", "reference_channel": "FR_az")");
    text = replaced(text, R"("channels": ["FL_ax", "FL_az", "FR_ax", "FR_az", "RL_ax", "RL_az", "RR_ax", "RR_az",
               "CH_ax", "CH_az", "SE_ax", "SE_az"],)",
                    "");
    const TestDefinition t = readTestDefinition(writeTestFolder("roles_three", text));
    EXPECT_EQ(t.rear_sensors, (std::vector<std::string>{"R"}));
    EXPECT_EQ(t.front_sensors, (std::vector<std::string>{"FL", "FR"}));
    EXPECT_EQ(t.reference_channel, "FR_az");
    EXPECT_EQ(t.chassis_sensor, "BODY");
    EXPECT_EQ(t.cabin_sensor, "");  // no SE listed: no cabin sensor
    EXPECT_TRUE(t.isHubVertical("R_az"));
    EXPECT_EQ(resolveChannelRoles({"{reference}", "{rear}", "{chassis}", "FL_ax"}, t, "spec"),
              (std::vector<std::string>{"FR_az", "R_az", "BODY_az", "FL_ax"}));
}

TEST(TestDefinitionRoles, MappingsThatNameNoListedSensorAreInputErrors) {
    struct Case {
        const char* added;
        const char* field;
        const char* value;
    };
    const Case cases[] = {
        {R"("rear_sensors": ["RL", "XX"])", "rear_sensors[1]", "XX"},
        {R"("front_sensors": [])", "front_sensors", "0 sensors"},
        {R"("front_sensors": ["FL", "FR", "CH"])", "front_sensors", "3 sensors"},
        {R"("rear_sensors": ["RL", "FL"])", "rear_sensors", "also a front sensor"},
        {R"("reference_channel": "XX_az")", "reference_channel", "XX_az"},
        {R"("reference_channel": "FL_Fz")", "reference_channel", "FL_Fz"},
        {R"("chassis_sensor": "FRAME")", "chassis_sensor", "FRAME"},
        {R"("cabin_sensor": "SEAT")", "cabin_sensor", "SEAT"},
    };
    for (const Case& c : cases) {
        const std::string text = replaced(kValidJson, R"("runs": 15)", std::string(R"("runs": 15, )") + c.added);
        const std::string msg = readError(writeTestFolder("roles_bad", text));
        EXPECT_NE(msg.find(c.field), std::string::npos) << c.added << " -> " << msg;
        EXPECT_NE(msg.find(c.value), std::string::npos) << c.added << " -> " << msg;
        EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    }
}

TEST(TestDefinitionRoles, AnAxleWithoutHubSensorsIsAnErrorWhereItIsNeeded) {
    std::string text = replaced(kValidJson, R"("sensors": ["FL", "FR", "RL", "RR", "CH", "SE"])",
                                R"("sensors": ["FL", "FR", "R"])");
    text = replaced(text, R"("channels": ["FL_ax", "FL_az", "FR_ax", "FR_az", "RL_ax", "RL_az", "RR_ax", "RR_az",
               "CH_ax", "CH_az", "SE_ax", "SE_az"],)",
                    "");
    // A test may have no hub sensor on an axle (a loads-only record); the rear channel of
    // the record objective then cannot be resolved, and says why.
    const TestDefinition t = readTestDefinition(writeTestFolder("roles_unnamed", text));
    EXPECT_TRUE(t.rear_sensors.empty());
    try {
        resolveChannelRole("{rear}", t, "spec");
        FAIL() << "{rear} without a rear hub sensor must throw";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("rear_sensors"), std::string::npos) << msg;
        EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    }
}

TEST(TestDefinitionRoles, UnknownOrUnfilledRolesAreInputErrors) {
    TestDefinition t;
    t.chassis_sensor = "";
    EXPECT_THROW(resolveChannelRole("{front}", t, "spec record.channels"), InputError);
    try {
        resolveChannelRole("{chassis}", t, "spec record.channels");
        FAIL() << "no chassis sensor must throw";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("chassis_sensor"), std::string::npos) << e.what();
    }
    EXPECT_EQ(resolveChannelRole("RL_az", t, "spec"), "RL_az");
}

namespace {

/// kValidJson as a braking test: the obstacle and the impact time replaced by the manoeuvre.
std::string brakingJson(const std::string& braking = R"("braking": {"start_s": 0.5, "demand": 0.8, "rise_time_s": 0.25})") {
    std::string text = replaced(kValidJson, R"("front_impact_time_s": 0.75,)", R"("kind": "braking",)" + braking + ",");
    const auto a = text.find(R"("obstacle")"), b = text.find(R"("kind")");
    return text.erase(a, b - a);
}

}  // namespace

TEST(TestKinds, ABumpTestIsTheDefault) {
    const TestDefinition t = readTestDefinition(writeTestFolder("kind_default", kValidJson));
    EXPECT_EQ(t.kind, TestKind::Bump);
    EXPECT_EQ(t.payload.mass_kg, 0.0);
    EXPECT_NO_THROW(requireBumpTest(t, "x"));
}

TEST(TestKinds, ABrakingTestReadsItsManoeuvreAndNeedsNoObstacle) {
    const TestDefinition t = readTestDefinition(writeTestFolder("kind_braking", brakingJson()));
    EXPECT_EQ(t.kind, TestKind::Braking);
    EXPECT_DOUBLE_EQ(t.braking.start_s, 0.5);
    EXPECT_DOUBLE_EQ(t.braking.demand, 0.8);
    EXPECT_DOUBLE_EQ(t.braking.rise_time_s, 0.25);
    try {
        requireBumpTest(t, "the calibration");
        FAIL();
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("test.json: kind"), std::string::npos) << msg;
        EXPECT_NE(msg.find("the calibration"), std::string::npos) << msg;
    }
}

TEST(TestKinds, EachKindRejectsTheOthersFields) {
    std::string msg = readError(writeTestFolder("kind_mixed1", replaced(kValidJson, R"("runs": 15)",
                                                                         R"("runs": 15, "braking": {"start_s": 1})")));
    EXPECT_NE(msg.find("braking"), std::string::npos) << msg;
    msg = readError(writeTestFolder("kind_mixed2", replaced(brakingJson(), R"("kind")", R"("front_impact_time_s": 0.7, "kind")")));
    EXPECT_NE(msg.find("front_impact_time_s"), std::string::npos) << msg;
    msg = readError(writeTestFolder("kind_unknown", replaced(kValidJson, R"("runs": 15)", R"("runs": 15, "kind": "lift")")));
    EXPECT_NE(msg.find("kind"), std::string::npos) << msg;
    EXPECT_NE(msg.find("braking"), std::string::npos) << msg;  // the expected names are listed
}

TEST(TestKinds, BrakingFieldsOutOfRangeNameTheField) {
    std::string msg = readError(writeTestFolder("brake_late", brakingJson(R"("braking": {"start_s": 5.0})")));
    EXPECT_NE(msg.find("braking.start_s"), std::string::npos) << msg;
    msg = readError(writeTestFolder("brake_demand", brakingJson(R"("braking": {"start_s": 1, "demand": 1.5})")));
    EXPECT_NE(msg.find("braking.demand"), std::string::npos) << msg;
    msg = readError(writeTestFolder("brake_none", brakingJson(R"("braking_typo": {})")));
    EXPECT_NE(msg.find("braking"), std::string::npos) << msg;
}

TEST(TestKinds, ALiftCycleReadsItsValveStandsStillAndRejectsTheOthersFields) {
    // kValidJson as a lift cycle: no obstacle, impact time or speed; a lift with its valve.
    std::string lift = replaced(kValidJson, R"("front_impact_time_s": 0.75,)",
                                R"("kind": "lift_cycle", "lift": {"start_height_m": 0.5, "valve": {"time_s": [0.5, 1.0], "command": [0, -1]}},)");
    const auto a = lift.find(R"("obstacle")"), b = lift.find(R"("kind")");
    lift.erase(a, b - a);
    lift = replaced(lift, R"("speed_kmh": 11.0,)", "");
    const TestDefinition t = readTestDefinition(writeTestFolder("kind_lift", lift));
    EXPECT_EQ(t.kind, TestKind::LiftCycle);
    EXPECT_DOUBLE_EQ(t.lift.start_height_m, 0.5);
    EXPECT_EQ(t.lift.valve_command, (std::vector<double>{0, -1}));
    std::string msg = readError(writeTestFolder("lift_speed", replaced(lift, R"("kind")", R"("speed_kmh": 11.0, "kind")")));
    EXPECT_NE(msg.find("speed_kmh"), std::string::npos) << msg;
    msg = readError(writeTestFolder("lift_command", replaced(lift, "[0, -1]", "[0, -1.5]")));
    EXPECT_NE(msg.find("lift.valve.command[1]"), std::string::npos) << msg;
    msg = readError(writeTestFolder("lift_times", replaced(lift, "[0.5, 1.0]", "[1.0, 0.5]")));
    EXPECT_NE(msg.find("lift.valve.time_s[1]"), std::string::npos) << msg;
    msg = readError(writeTestFolder("lift_count", replaced(lift, "[0, -1]", "[0]")));
    EXPECT_NE(msg.find("lift.valve.command"), std::string::npos) << msg;
    // A bump test may give a start height, never a valve.
    msg = readError(writeTestFolder("bump_valve", replaced(kValidJson, R"("runs": 15)",
                                                            R"("runs": 15, "lift": {"valve": {"time_s": [0], "command": [0]}})")));
    EXPECT_NE(msg.find("lift.valve"), std::string::npos) << msg;
}

TEST(TestKinds, APayloadNeedsAPhysicalInertia) {
    const std::string good = R"("runs": 15, "payload": {"mass_kg": 1000, "com_m": [1.3, 0, 1.5], "inertia_kgm2": [100, 120, 90]})";
    const TestDefinition t = readTestDefinition(writeTestFolder("payload_ok", replaced(kValidJson, R"("runs": 15)", good)));
    EXPECT_DOUBLE_EQ(t.payload.mass_kg, 1000);
    EXPECT_DOUBLE_EQ(t.payload.com_m[2], 1.5);
    EXPECT_EQ(t.payload.body, "forks");
    std::string msg = readError(writeTestFolder(
        "payload_neg", replaced(kValidJson, R"("runs": 15)", R"("runs": 15, "payload": {"mass_kg": 1000, "com_m": [1, 0, 1], "inertia_kgm2": [-1, 1, 1]})")));
    EXPECT_NE(msg.find("payload.inertia_kgm2[0]"), std::string::npos) << msg;
    msg = readError(writeTestFolder(
        "payload_tri", replaced(kValidJson, R"("runs": 15)", R"("runs": 15, "payload": {"mass_kg": 1000, "com_m": [1, 0, 1], "inertia_kgm2": [1, 1, 10]})")));
    EXPECT_NE(msg.find("triangle"), std::string::npos) << msg;
}

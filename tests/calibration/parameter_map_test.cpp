#include "calibration/parameter_map.h"
#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

CalibrationSpec specOf(const std::string& parameters) {
    return readCalibrationSpecText("{\"parameters\": [" + parameters + "]}", "spec.json");
}

std::string errorOf(const std::string& parameters, const VehicleSpec& v) {
    try {
        ParameterMap(specOf(parameters), v);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ParameterMap, InitialValuesComeFromTheVehicleAndCoordinatesAreLogChanges) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const ParameterMap map(specOf(R"({"name": "contact.rear.obstacle.K", "lower_factor": 0.1, "upper_factor": 10},
                                     {"name": "hub.front.Ktz", "lower": 1e7, "upper": 1e9, "scale": "linear"})"),
                           v);
    ASSERT_EQ(map.size(), 2u);
    EXPECT_DOUBLE_EQ(map.parameters()[0].initial, v.contacts.at("rear").obstacle.stiffness_N_per_m_pow);
    EXPECT_DOUBLE_EQ(map.parameters()[1].initial, v.bushing("hub_FL").law.stiffness_translation_N_per_m[2]);
    EXPECT_NEAR(map.lowerZ()[0], std::log(0.1), 1e-12);
    EXPECT_NEAR(map.upperZ()[0], std::log(10.0), 1e-12);
    const std::vector<double> z0 = map.toOptimiser(map.initialPhysical());
    EXPECT_DOUBLE_EQ(z0[0], 0.0);
    EXPECT_DOUBLE_EQ(z0[1], 0.0);
    const std::vector<double> x = map.toPhysical({std::log(2.0), 0.5});
    EXPECT_NEAR(x[0], 2.0 * map.parameters()[0].initial, 1e-6 * x[0]);
    EXPECT_NEAR(x[1], 1.5 * map.parameters()[1].initial, 1e-6 * x[1]);
}

TEST(ParameterMap, HubTermsFollowTheHomologousRuleOnTheirAxle) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const ParameterMap map(specOf(R"({"name": "hub.rear.Ctx", "lower_factor": 0.1, "upper_factor": 10},
                                     {"name": "contact.front.ground.Cmax", "lower_factor": 0.1, "upper_factor": 10})"),
                           v);
    const VehicleSpec c = map.apply(v, {1.23e5, 4.5e3});
    EXPECT_DOUBLE_EQ(c.bushing("hub_RL").law.damping_translation_N_s_per_m[0], 1.23e5);
    EXPECT_DOUBLE_EQ(c.bushing("hub_RR").law.damping_translation_N_s_per_m[0], 1.23e5);
    EXPECT_DOUBLE_EQ(c.bushing("hub_FL").law.damping_translation_N_s_per_m[0],
                     v.bushing("hub_FL").law.damping_translation_N_s_per_m[0]);
    EXPECT_DOUBLE_EQ(c.contacts.at("front").ground.damping_max_N_s_per_m, 4.5e3);
    EXPECT_DOUBLE_EQ(c.contacts.at("rear").ground.damping_max_N_s_per_m, v.contacts.at("rear").ground.damping_max_N_s_per_m);

    VehicleSpec uneven = v;
    uneven.updBushing("hub_RR").law.damping_translation_N_s_per_m[0] *= 2;
    EXPECT_NE(errorOf(R"({"name": "hub.rear.Ctx", "lower_factor": 0.1, "upper_factor": 10})", uneven).find("homologous"),
              std::string::npos);
}

TEST(ParameterMap, CalibratedVehicleFileStandsAloneAndReadsBack) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const ParameterMap map(specOf(R"({"name": "hub.front.Kty", "lower_factor": 0.1, "upper_factor": 10},
                                     {"name": "contact.rear.ground.K", "lower_factor": 0.1, "upper_factor": 10})"),
                           v);
    nlohmann::json doc = readVehicleJsonInlined(kVehicle);
    map.applyToJson(doc, {2e8, 1.5e7});
    const std::string dir = testing_scratch::scratchDir("calibrated_vehicle");
    std::filesystem::create_directories(dir);
    writeJsonFile(dir + "/vehicle.json", doc);
    const VehicleSpec back = readVehicleSpec(dir + "/vehicle.json");
    EXPECT_DOUBLE_EQ(back.bushing("hub_FL").law.stiffness_translation_N_per_m[1], 2e8);
    EXPECT_DOUBLE_EQ(back.bushing("hub_FR").law.stiffness_translation_N_per_m[1], 2e8);
    EXPECT_DOUBLE_EQ(back.contacts.at("rear").ground.stiffness_N_per_m_pow, 1.5e7);
    EXPECT_EQ(back.bodies.size(), v.bodies.size());
    std::filesystem::remove_all(dir);
}

TEST(ParameterMap, VehicleMismatchesNameSpecFileAndField) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    std::string e = errorOf(R"({"name": "contact.middle.ground.K", "lower_factor": 0.1, "upper_factor": 10})", v);
    EXPECT_NE(e.find("spec.json: parameters[0].name"), std::string::npos) << e;
    EXPECT_NE(e.find("\"middle\""), std::string::npos) << e;
    e = errorOf(R"({"name": "hub.front.Ktz", "lower": 1e9, "upper": 2e9})", v);
    EXPECT_NE(e.find("outside the bounds"), std::string::npos) << e;
    e = errorOf(R"({"name": "hub.front.Kry", "lower_factor": 0.1, "upper_factor": 10})", v);  // 0 in the file
    EXPECT_NE(e.find("log scaling"), std::string::npos) << e;
}

TEST(ParameterMap, EveryTermOfTheTablesReachesOneFieldAlikeInTheSpecAndInTheFile) {
    VehicleSpec v = readVehicleSpec(kVehicle);
    // Every hub term of the front axle non-zero: a parameter of value 0 cannot be scaled.
    for (const auto& s : v.stations)
        if (s.axle == "front")
            for (const HubTerm& t : kHubTerms) {
                double& x = (v.updBushing(s.bushing).law.*t.vector)[t.axis];
                if (x == 0) x = 1.0;
            }
    std::string parameters;
    auto add = [&](const std::string& name) {
        parameters += std::string(parameters.empty() ? "" : ",") + "{\"name\": \"" + name +
                      "\", \"lower_factor\": 0.5, \"upper_factor\": 2}";
    };
    for (const ContactSurface& s : kContactSurfaces)
        for (const ContactTerm& t : kContactTerms) add(std::string("contact.front.") + s.name + "." + t.name);
    for (const HubTerm& t : kHubTerms) add(std::string("hub.front.") + t.name);
    const CalibrationSpec spec = specOf(parameters);
    const ParameterMap map(spec, v);
    ASSERT_EQ(map.size(), std::size(kContactSurfaces) * std::size(kContactTerms) + std::size(kHubTerms));
    std::vector<double> x = map.initialPhysical();
    for (double& xi : x) xi *= 1.5;

    // Each value lands in its own field: read back, every parameter has its new value.
    EXPECT_EQ(ParameterMap(spec, map.apply(v, x)).initialPhysical(), x);
    nlohmann::json doc = readVehicleJsonInlined(kVehicle);
    map.applyToJson(doc, x);
    const std::string dir = testing_scratch::scratchDir("every_term");
    std::filesystem::create_directories(dir);
    writeJsonFile(dir + "/vehicle.json", doc);
    EXPECT_EQ(ParameterMap(spec, readVehicleSpec(dir + "/vehicle.json")).initialPhysical(), x);
    std::filesystem::remove_all(dir);
    for (std::size_t i = 0; i < map.size(); ++i) EXPECT_FALSE(map.parameters()[i].unit.empty()) << map.names()[i];
}

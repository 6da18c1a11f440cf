#include "calibration/parameter_map.h"
#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/number_format.h"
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

/// The Traigo 80 standing alone in a scratch folder, its tyre contacts from one of its
/// alternative files ("" keeps vehicle.json's).
std::string traigoWithContacts(const std::string& contacts, const std::string& dir) {
    nlohmann::json doc = readVehicleJsonInlined(kVehicle);
    if (!contacts.empty())
        doc["tyre_contacts"] = readJsonFile(std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/" + contacts);
    std::filesystem::create_directories(dir);
    writeJsonFile(dir + "/vehicle.json", doc);
    return dir + "/vehicle.json";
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

TEST(ParameterMap, AValueARoundingOffItsBoundIsOnTheBoundAndAnyMoreIsRefused) {
    // A calibration that ends on a bound writes the value back a rounding away from it
    // (0.6999999999999998 for a part's centre at 0.7): the next run must accept the file.
    VehicleSpec v = readVehicleSpec(kVehicle);
    const double k = v.bushing("hub_FL").law.stiffness_translation_N_per_m[2];
    v.updBushing("hub_FL").law.stiffness_translation_N_per_m[2] = k * (1 - 2e-16);
    v.updBushing("hub_FR").law.stiffness_translation_N_per_m[2] = k * (1 - 2e-16);
    const std::string spec = R"({"name": "hub.front.Ktz", "lower": )" + formatNumber(k) + R"(, "upper": 1e9})";
    const ParameterMap map(specOf(spec), v);
    EXPECT_EQ(map.initialPhysical().at(0), k);
    v.updBushing("hub_FL").law.stiffness_translation_N_per_m[2] = k * (1 - 1e-9);
    v.updBushing("hub_FR").law.stiffness_translation_N_per_m[2] = k * (1 - 1e-9);
    EXPECT_NE(errorOf(spec, v).find("outside the bounds"), std::string::npos);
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
    std::size_t impactTerms = 0;  // the Traigo 80's contacts are all IMPACT (TMeasy, LuGre: below)
    for (const ContactSurface& s : kContactSurfaces)
        for (const ContactTerm& t : kContactTerms)
            if (t.law == ContactTermLaw::Impact) {
                add(std::string("contact.front.") + s.name + "." + t.name);
                ++impactTerms;
            }
    for (const HubTerm& t : kHubTerms) add(std::string("hub.front.") + t.name);
    const CalibrationSpec spec = specOf(parameters);
    const ParameterMap map(spec, v);
    ASSERT_EQ(impactTerms, 2u * 4u);
    ASSERT_EQ(map.size(), impactTerms + std::size(kHubTerms));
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

TEST(ParameterMap, TmeasyTermsAndTheLawFollowingAliasesLandInTheSpecAndTheFile) {
    const std::string dir = testing_scratch::scratchDir("tmeasy_terms");
    const std::string file = traigoWithContacts("tyre-contacts-tmeasy.json", dir);
    const VehicleSpec v = readVehicleSpec(file);
    const CalibrationSpec spec = specOf(R"({"name": "contact.front.ground.a1", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.ground.a2", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.ground.d", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.rear.ground.stiffness", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.rear.ground.damping", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.obstacle.stiffness", "lower_factor": 0.5, "upper_factor": 2})");
    const ParameterMap map(spec, v);
    const TmeasyVerticalSpec& front = v.contacts.at("front").ground.tmeasy;
    EXPECT_EQ(map.initialPhysical(),
              (std::vector<double>{front.a1_N_per_m, front.a2_N_per_m2, front.damping_N_s_per_m,
                                   v.contacts.at("rear").ground.tmeasy.a1_N_per_m,
                                   v.contacts.at("rear").ground.tmeasy.damping_N_s_per_m,
                                   v.contacts.at("front").obstacle.stiffness_N_per_m_pow}));
    EXPECT_EQ(map.parameters()[3].unit, "N/m");     // stiffness on TMeasy: a1
    EXPECT_EQ(map.parameters()[5].unit, "N/m^m");   // stiffness on IMPACT: K
    const std::vector<double> x = {2.5e6, 4.0e7, 6000.0, 2.0e6, 4500.0, 5.0e6};
    const VehicleSpec a = map.apply(v, x);
    EXPECT_EQ(a.contacts.at("front").ground.tmeasy.a1_N_per_m, 2.5e6);
    EXPECT_EQ(a.contacts.at("front").ground.tmeasy.a2_N_per_m2, 4.0e7);
    EXPECT_EQ(a.contacts.at("front").ground.tmeasy.damping_N_s_per_m, 6000.0);
    EXPECT_EQ(a.contacts.at("rear").ground.tmeasy.a1_N_per_m, 2.0e6);
    EXPECT_EQ(a.contacts.at("rear").ground.tmeasy.a2_N_per_m2, v.contacts.at("rear").ground.tmeasy.a2_N_per_m2);
    EXPECT_EQ(a.contacts.at("rear").ground.tmeasy.damping_N_s_per_m, 4500.0);
    EXPECT_EQ(a.contacts.at("front").obstacle.stiffness_N_per_m_pow, 5.0e6);

    nlohmann::json doc = readVehicleJsonInlined(file);
    map.applyToJson(doc, x);
    const nlohmann::json& t = doc["tyre_contacts"]["front"]["ground"]["tmeasy"];
    EXPECT_EQ(t["a1_N_per_m"].get<double>(), 2.5e6);
    EXPECT_EQ(t["a2_N_per_m2"].get<double>(), 4.0e7);
    EXPECT_EQ(t["damping_N_s_per_m"].get<double>(), 6000.0);
    EXPECT_FALSE(t.contains("load_deflection_table"));  // the parabola replaces the table it came from
    EXPECT_EQ(doc["tyre_contacts"]["rear"]["ground"]["tmeasy"]["a2_N_per_m2"].get<double>(),
              v.contacts.at("rear").ground.tmeasy.a2_N_per_m2);
    writeJsonFile(dir + "/calibrated.json", doc);
    EXPECT_EQ(ParameterMap(spec, readVehicleSpec(dir + "/calibrated.json")).initialPhysical(), x);

    const std::string e = errorOf(R"({"name": "contact.front.ground.K", "lower_factor": 0.5, "upper_factor": 2})", v);
    EXPECT_NE(e.find("spec.json: parameters[0].name: contact.front.ground.K: this contact uses the tmeasy normal law "
                     "(terms a1|a2|d"),
              std::string::npos)
        << e;
    const std::string f = errorOf(R"({"name": "contact.front.obstacle.a1", "lower_factor": 0.5, "upper_factor": 2})", v);
    EXPECT_NE(f.find("uses the impact normal law (terms K|Cmax|m|dmax"), std::string::npos) << f;
    std::filesystem::remove_all(dir);
}

TEST(ParameterMap, TmeasyTreadTermsLandInTheSpecAndTheFileAndNeedATmeasyFriction) {
    const std::string dir = testing_scratch::scratchDir("tmeasy_tread_terms");
    const std::string file = traigoWithContacts("tyre-contacts-tmeasy.json", dir);
    const VehicleSpec v = readVehicleSpec(file);
    const CalibrationSpec spec = specOf(R"({"name": "contact.rear.ground.cx", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.rear.ground.dx", "lower_factor": 0.5, "upper_factor": 2})");
    const ParameterMap map(spec, v);
    EXPECT_EQ(map.initialPhysical(), (std::vector<double>{3e6, 2e4}));  // the file's tread
    const std::vector<double> x = {4.5e6, 1.2e4};
    const TmeasyLongitudinalSpec t = map.apply(v, x).contacts.at("rear").ground.tmeasy_longitudinal;
    EXPECT_EQ(t.stiffness_N_per_m, 4.5e6);
    EXPECT_EQ(t.damping_N_s_per_m, 1.2e4);
    nlohmann::json doc = readVehicleJsonInlined(file);
    map.applyToJson(doc, x);
    const nlohmann::json& j = doc["tyre_contacts"]["rear"]["ground"]["tmeasy_longitudinal"];
    EXPECT_EQ(j["stiffness_N_per_m"].get<double>(), 4.5e6);
    EXPECT_EQ(j["damping_N_s_per_m"].get<double>(), 1.2e4);
    writeJsonFile(dir + "/calibrated.json", doc);
    EXPECT_EQ(ParameterMap(spec, readVehicleSpec(dir + "/calibrated.json")).initialPhysical(), x);
    // The obstacle contact keeps the smooth Coulomb curve: no tread to calibrate.
    const std::string e = errorOf(R"({"name": "contact.rear.obstacle.cx", "lower_factor": 0.5, "upper_factor": 2})", v);
    EXPECT_NE(e.find("contact.rear.obstacle.cx: this contact uses the coulomb friction law, not tmeasy"), std::string::npos)
        << e;
    EXPECT_NE(e.find("cx|dx"), std::string::npos) << e;
    std::filesystem::remove_all(dir);
}

TEST(ParameterMap, LugreTermsLandInTheSpecAndTheFileAndNeedALugreContact) {
    const std::string dir = testing_scratch::scratchDir("lugre_terms");
    const std::string file = traigoWithContacts("tyre-contacts-lugre.json", dir);
    const VehicleSpec v = readVehicleSpec(file);
    const CalibrationSpec spec = specOf(R"({"name": "contact.front.ground.sigma0", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.ground.sigma1", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.ground.sigma2", "lower_factor": 0.5, "upper_factor": 2},
        {"name": "contact.front.ground.vs", "lower_factor": 0.5, "upper_factor": 2})");
    const ParameterMap map(spec, v);
    EXPECT_EQ(map.initialPhysical(), (std::vector<double>{40.0, 4.9487, 0.0018, 12.5}));  // the README's figures
    const std::vector<double> x = {60.0, 3.0, 0.002, 10.0};
    const LugreFrictionSpec l = map.apply(v, x).contacts.at("front").ground.lugre;
    EXPECT_EQ(l.sigma0_per_m, 60.0);
    EXPECT_EQ(l.sigma1_s_per_m, 3.0);
    EXPECT_EQ(l.sigma2_s_per_m, 0.002);
    EXPECT_EQ(l.stribeck_velocity_mps, 10.0);
    nlohmann::json doc = readVehicleJsonInlined(file);
    map.applyToJson(doc, x);
    const nlohmann::json& j = doc["tyre_contacts"]["front"]["ground"]["lugre"];
    EXPECT_EQ(j["sigma0_per_m"].get<double>(), 60.0);
    EXPECT_EQ(j["sigma1_s_per_m"].get<double>(), 3.0);
    EXPECT_EQ(j["sigma2_s_per_m"].get<double>(), 0.002);
    EXPECT_EQ(j["stribeck_velocity_mps"].get<double>(), 10.0);
    writeJsonFile(dir + "/calibrated.json", doc);
    EXPECT_EQ(ParameterMap(spec, readVehicleSpec(dir + "/calibrated.json")).initialPhysical(), x);
    const std::string e =
        errorOf(R"({"name": "contact.front.obstacle.sigma0", "lower_factor": 0.5, "upper_factor": 2})", v);
    EXPECT_NE(e.find("parameters[0].name: contact.front.obstacle.sigma0: this contact uses the coulomb friction law"),
              std::string::npos)
        << e;
    std::filesystem::remove_all(dir);
}

namespace {
const SolidPart& partOf(const VehicleSpec& v, const std::string& body, const std::string& name) {
    for (const auto& p : v.body(body).parts)
        if (p.name == name) return p;
    throw std::runtime_error("no part " + name);
}
}  // namespace

// The counterweight 0.1 m forward at x = -2.7 m: the Traigo 80's balance (README) gives by
// hand m_cw = (14,695.35 - 0.7 x 8,943) / 2.0 = 4,217.625 kg and m_frame = 4,725.375 kg.
TEST(ParameterMap, APartPositionMovesItAndTheBalanceResolvesTheMasses) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const CalibrationSpec spec = specOf(R"({"name": "mass.chassis.counterweight.x", "lower_offset": -0.1, "upper_offset": 0.2},
                                           {"name": "mass.chassis.frame.z", "lower": 0.6, "upper": 0.9})");
    EXPECT_EQ(spec.parameters[0].scale, ParameterScale::Linear);  // positions default to linear
    const ParameterMap map(spec, v);
    EXPECT_NEAR(map.parameters()[0].initial, -2.8, 1e-12);
    EXPECT_NEAR(map.parameters()[0].lower, -2.9, 1e-12);
    EXPECT_NEAR(map.parameters()[0].upper, -2.6, 1e-12);
    EXPECT_EQ(map.parameters()[0].unit, "m");
    // Quarter-range coordinates: w = 0.3 / 4 = 0.075 m and 0.3 / 4 = 0.075 m.
    EXPECT_NEAR(map.lowerZ()[0], -0.1 / 0.075, 1e-9);
    EXPECT_NEAR(map.upperZ()[0], 0.2 / 0.075, 1e-9);
    EXPECT_NEAR(map.toOptimiser({-2.7, 0.75})[0], 0.1 / 0.075, 1e-9);
    EXPECT_NEAR(map.toPhysical({0.0, 1.0})[1], 0.75 + 0.075, 1e-12);

    const std::vector<double> x = {-2.7, 0.8};
    const VehicleSpec a = map.apply(v, x);
    EXPECT_NEAR(partOf(a, "chassis", "counterweight").mass_kg, 4217.625, 1e-9);
    EXPECT_NEAR(partOf(a, "chassis", "frame").mass_kg, 4725.375, 1e-9);
    EXPECT_EQ(partOf(a, "chassis", "frame").center_m[2], 0.8);
    EXPECT_NEAR(a.totalMass_kg(), 17280.0, 1e-9);
    double q = 0;
    for (const auto& b : a.bodies) q += b.mass.mass_kg * b.mass.com_m[0];
    EXPECT_NEAR(q, -2.3 * 7925.0, 1e-8);

    nlohmann::json doc = readVehicleJsonInlined(kVehicle);
    map.applyToJson(doc, x);
    const nlohmann::json& chassis = doc["bodies"][0];
    ASSERT_EQ(chassis["name"], "chassis");
    EXPECT_NEAR(chassis["parts"][2]["mesh_position_m"][0].get<double>(), -2.7, 1e-12);  // the mesh moved
    EXPECT_NEAR(chassis["parts"][2]["mass_kg"].get<double>(), 4217.625, 1e-9);
    EXPECT_NEAR(chassis["parts"][0]["mass_kg"].get<double>(), 4725.375, 1e-9);
    EXPECT_EQ(chassis["parts"][0]["center_m"][2].get<double>(), 0.8);
    const std::string dir = testing_scratch::scratchDir("mass_positions");
    std::filesystem::create_directories(dir);
    writeJsonFile(dir + "/vehicle.json", doc);
    const VehicleSpec back = readVehicleSpec(dir + "/vehicle.json");
    const std::vector<double> again = ParameterMap(spec, back).initialPhysical();
    EXPECT_NEAR(again[0], -2.7, 1e-12);
    EXPECT_EQ(again[1], 0.8);
    EXPECT_NEAR(partOf(back, "chassis", "counterweight").mass_kg, 4217.625, 1e-9);
    for (std::size_t i = 0; i < back.bodies.size(); ++i)
        EXPECT_NEAR(back.bodies[i].mass.inertia_kgm2[1][1], a.bodies[i].mass.inertia_kgm2[1][1],
                    1e-9 * a.bodies[i].mass.inertia_kgm2[1][1])
            << back.bodies[i].name;
    std::filesystem::remove_all(dir);
}

TEST(ParameterMap, PitchInertiaScaleGivesTheFactorExactlyAndKeepsRoll) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const CalibrationSpec spec = specOf(R"({"name": "mass.chassis.Iyy_scale", "lower_factor": 0.7, "upper_factor": 1.3})");
    const ParameterMap map(spec, v);
    EXPECT_EQ(map.initialPhysical(), std::vector<double>{1.0});
    EXPECT_EQ(map.parameters()[0].scale, ParameterScale::Log);
    const VehicleSpec a = map.apply(v, {0.8});
    const Mat3d& I0 = v.body("chassis").mass.inertia_kgm2;
    const Mat3d& I = a.body("chassis").mass.inertia_kgm2;
    EXPECT_NEAR(I[1][1], 0.8 * I0[1][1], 1e-12 * I0[1][1]);
    EXPECT_NEAR(I[0][0], I0[0][0], 1e-12 * I0[0][0]);
    EXPECT_EQ(checkInertiaPhysical(I), "");
    EXPECT_EQ(a.body("chassis").mass.mass_kg, v.body("chassis").mass.mass_kg);
    EXPECT_EQ(a.body("chassis").mass.com_m, v.body("chassis").mass.com_m);

    nlohmann::json doc = readVehicleJsonInlined(kVehicle);
    map.applyToJson(doc, {0.8});
    EXPECT_EQ(doc["bodies"][0]["Iyy_scale"].get<double>(), 0.8);
    const std::string dir = testing_scratch::scratchDir("inertia_scale");
    std::filesystem::create_directories(dir);
    writeJsonFile(dir + "/vehicle.json", doc);
    const VehicleSpec back = readVehicleSpec(dir + "/vehicle.json");
    EXPECT_NEAR(back.body("chassis").mass.inertia_kgm2[1][1], I[1][1], 1e-9 * I[1][1]);
    std::filesystem::remove_all(dir);

    // Below the limit S_zz / Iyy the body would need a negative spread fore-aft.
    try {
        map.apply(v, {0.01});
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("mass.chassis.Iyy_scale = 0.01: "), std::string::npos) << m;
        EXPECT_NE(m.find("bodies \"chassis\": Iyy_scale 0.01 is below its limit"), std::string::npos) << m;
    }
    const std::string e = errorOf(R"({"name": "mass.chassis.Iyy_scale", "lower": 0.01, "upper": 1.3})", v);
    EXPECT_NE(e.find("spec.json: parameters[0]: the bounds of the mass parameters reach a vehicle the mass balance "
                     "cannot hold"),
              std::string::npos)
        << e;
}

TEST(ParameterMap, MassParameterErrorsNameTheFileAndTheField) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    std::string e = errorOf(R"({"name": "mass.chassis.ballast.x", "lower": -3, "upper": -2})", v);
    EXPECT_NE(e.find("spec.json: parameters[0].name: body \"chassis\""), std::string::npos) << e;
    EXPECT_NE(e.find("no part named \"ballast\""), std::string::npos) << e;
    e = errorOf(R"({"name": "mass.crane.Iyy_scale", "lower": 0.5, "upper": 2})", v);
    EXPECT_NE(e.find("spec.json: parameters[0].name: the vehicle"), std::string::npos) << e;
    EXPECT_NE(e.find("has no body \"crane\""), std::string::npos) << e;
    // The counterweight allowed onto the frame's x: no balance separates the two.
    e = errorOf(R"({"name": "mass.chassis.counterweight.x", "lower": -2.9, "upper": -0.65})", v);
    EXPECT_NE(e.find("parameters[0]: the bounds of the mass parameters reach a vehicle the mass balance cannot hold: "
                     "mass.chassis.counterweight.x = -0.65"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("greater than zero"), std::string::npos) << e;
}

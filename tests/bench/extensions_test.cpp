// Each extension of the catalogue edits the vehicle the way its physics says, and the
// command-line syntax is checked.
#include "bench/extensions/model_extension.h"
#include "bench/forklift_model.h"
#include "bench/mass_balance.h"
#include "bench/road_profile.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace forkbench;

namespace {
const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

VehicleSpec withExtension(const std::string& setting) {
    VehicleSpec spec = readVehicleSpec(kVehicle);
    applyExtensions(spec, {parseExtensionSetting(setting)}, "test");
    return spec;
}

double staticTyreLoad(const VehicleSpec& spec, const std::string& axle) {
    const ForkliftModel model(spec, ObstacleDefinition{});
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    const auto c = model.contacts().calcContacts(eq.state);
    double sum = 0;
    for (const auto& st : model.stations())
        if (st.spec->axle == axle)
            for (int i : st.tyreIndices) sum += c[i].ground.normalForce_N;
    return sum;
}
}  // namespace

TEST(Extensions, CatalogueHoldsTheStudysSuspects) {
    for (const char* id : {"battery_rattle", "rear_backlash", "chassis_flex", "carriage_rebound", "tire_progressive",
                           "cabin_mount_nonlinear", "obstacle_edge", "tyre_liftoff"})
        EXPECT_NO_THROW(findExtension(id)) << id;
    for (const auto& e : extensionCatalogue())
        for (const auto& p : e->parameters()) {
            EXPECT_LE(p.lower, p.defaultValue) << e->id() << "." << p.name;
            EXPECT_GE(p.upper, p.defaultValue) << e->id() << "." << p.name;
        }
}

TEST(Extensions, SettingSyntaxAndRangeErrors) {
    const ExtensionSetting s = parseExtensionSetting("battery_rattle:gap_m=0.003,friction_mu=0.2");
    EXPECT_EQ(s.id, "battery_rattle");
    EXPECT_DOUBLE_EQ(s.values.at("gap_m"), 0.003);
    EXPECT_THROW(parseExtensionSetting("battery_ratle"), InputError);
    EXPECT_THROW(parseExtensionSetting("battery_rattle:gap_m"), InputError);
    VehicleSpec spec = readVehicleSpec(kVehicle);
    try {
        applyExtensions(spec, {parseExtensionSetting("battery_rattle:gap_m=0.5")}, "cli");
        FAIL() << "out of range accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("gap_m = 0.5 is outside the expected range"), std::string::npos) << e.what();
    }
}

TEST(Extensions, BatteryRattleRestsOnItsFlangeWithTheSameWeight) {
    const VehicleSpec spec = withExtension("battery_rattle");
    EXPECT_EQ(spec.joint("battery_seat").type, JointType::Free);
    const ForkliftModel model(spec, ObstacleDefinition{});
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    for (const auto& b : model.bushings())
        if (b.spec->child == "battery") {
            const BushingSample s = b.force->calcSample(eq.state);
            // It carries its own weight on the flange, pressed in by mg / k.
            EXPECT_NEAR(s.load.force_A[2], 2824 * 9.81, 0.01 * 2824 * 9.81);
            EXPECT_NEAR(s.deflection.translation_m[2], -2824 * 9.81 / 5e7, 1e-5);
        }
}

TEST(Extensions, RearBacklashSitsAtTheBottomOfItsPlay) {
    const VehicleSpec spec = withExtension("rear_backlash:gap_m=0.003");
    const ForkliftModel model(spec, ObstacleDefinition{});
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    for (const auto& b : model.bushings())
        if (b.spec->child == "rear_axle") {
            const double dz = b.force->calcSample(eq.state).deflection.translation_m[2];
            EXPECT_GT(std::abs(dz), 0.003);  // through the whole play, then the contact
            EXPECT_LT(std::abs(dz), 0.003 + 1e-3);
        }
}

TEST(Extensions, ChassisFlexKeepsMassAndStaticLoads) {
    const VehicleSpec base = readVehicleSpec(kVehicle);
    const VehicleSpec flex = withExtension("chassis_flex");
    EXPECT_NEAR(flex.totalMass_kg(), base.totalMass_kg(), 1e-6);
    EXPECT_NO_THROW(flex.body("chassis_rear"));
    EXPECT_EQ(flex.joint("rear_pivot").parent, "chassis_rear");
    EXPECT_NEAR(staticTyreLoad(flex, "front"), staticTyreLoad(base, "front"), 0.005 * staticTyreLoad(base, "front"));
}

TEST(Extensions, TireProgressiveKeepsStaticDeflectionAndStiffens) {
    const VehicleSpec base = readVehicleSpec(kVehicle);
    const VehicleSpec prog = withExtension("tire_progressive:exponent=2.5");
    const WheelStationSpec& fl = base.stations.front();
    const double load = base.estimateStaticTyreLoad_N(fl);
    const ContactLawSpec& a = base.contacts.at("front").ground;
    const ContactLawSpec& b = prog.contacts.at("front").ground;
    const double p = std::pow(load / a.stiffness_N_per_m_pow, 1 / a.exponent);
    EXPECT_NEAR(b.stiffness_N_per_m_pow * std::pow(p, b.exponent), load, 1e-6 * load);
    // Tangent stiffness m F / p grows with the exponent.
    EXPECT_NEAR((b.exponent * load / p) / (a.exponent * load / p), 2.5 / 1.5, 1e-12);
}

TEST(Extensions, CabinMountsBecomeProgressive) {
    const VehicleSpec spec = withExtension("cabin_mount_nonlinear:reference_deflection_m=0.01");
    int progressive = 0;
    for (const auto& b : spec.bushings)
        if (b.child == "cabin") progressive += b.law.law == BushingLawType::Progressive;
    EXPECT_EQ(progressive, 4);
}

TEST(Extensions, ObstacleEdgeRoundsTheCorners) {
    ObstacleDefinition o;
    o.height_m = 0.033;
    o.top_width_m = 0.2;
    o.ramp_width_m = 0.05;
    const ObstacleProfile sharp = ObstacleProfile::trapezoid(o, 0.0);
    const ObstacleProfile round = sharp.rounded(0.01);
    EXPECT_NEAR(round.height_m(), 0.033, 1e-12);  // the top stays at its height
    EXPECT_GT(round.vertices().size(), sharp.vertices().size());
    // The top corner is cut: just behind it the rounded surface is lower.
    EXPECT_LT(round.heightAt(0.0505), sharp.heightAt(0.0505));
    EXPECT_EQ(withExtension("obstacle_edge:edge_radius_m=0.02").obstacle_edge_radius_m, 0.02);
}

TEST(Extensions, TyreLiftoffRestoresContactExcitation) {
    VehicleSpec spec = readVehicleSpec(kVehicle);
    spec.excitation = Excitation::Imposed;
    applyExtensions(spec, {parseExtensionSetting("tyre_liftoff")}, "test");
    EXPECT_EQ(spec.excitation, Excitation::Contact);
}

namespace {
/// Pitch inertia of bodies about their common COM, from their own mass properties
/// (parallel-axis theorem): the check does not reuse the code it checks.
struct PitchSum {
    double mass = 0, comX = 0, comZ = 0, Iyy = 0;
};
PitchSum pitchOf(const std::vector<const BodySpec*>& bodies) {
    PitchSum s;
    for (const BodySpec* b : bodies) {
        s.mass += b->mass.mass_kg;
        s.comX += b->mass.mass_kg * b->mass.com_m[0];
        s.comZ += b->mass.mass_kg * b->mass.com_m[2];
    }
    s.comX /= s.mass;
    s.comZ /= s.mass;
    for (const BodySpec* b : bodies) {
        const double dx = b->mass.com_m[0] - s.comX, dz = b->mass.com_m[2] - s.comZ;
        s.Iyy += b->mass.inertia_kgm2[1][1] + b->mass.mass_kg * (dx * dx + dz * dz);
    }
    return s;
}
}  // namespace

TEST(Extensions, ChassisFlexSplitsAScaledInertiaAndKeepsTheWholeBody) {
    // A calibration that scaled the chassis's pitch inertia (mass.chassis.Iyy_scale) must
    // not lose chassis_flex: the two halves together keep the scaled body's mass, COM and
    // pitch inertia.
    VehicleSpec scaled = readVehicleSpec(kVehicle);
    BodySpec& chassis = scaled.updBody("chassis");
    const double unscaledIyy = chassis.mass.inertia_kgm2[1][1];
    chassis.Iyy_scale = 0.85;
    chassis.Ixx_scale = 1.1;
    assembleBodyMass(chassis, "test");
    ASSERT_NEAR(chassis.mass.inertia_kgm2[1][1], 0.85 * unscaledIyy, 1e-9 * unscaledIyy);
    const PitchSum whole = pitchOf({&scaled.body("chassis")});
    VehicleSpec flex = scaled;
    applyExtensions(flex, {parseExtensionSetting("chassis_flex")}, "test");
    const PitchSum halves = pitchOf({&flex.body("chassis"), &flex.body("chassis_rear")});
    EXPECT_NEAR(halves.mass, whole.mass, 1e-9 * whole.mass);
    EXPECT_NEAR(halves.comX, whole.comX, 1e-9);
    EXPECT_NEAR(halves.comZ, whole.comZ, 1e-9);
    EXPECT_NEAR(halves.Iyy, whole.Iyy, 1e-9 * whole.Iyy);
    EXPECT_NEAR(halves.Iyy, 0.85 * unscaledIyy, 1e-9 * unscaledIyy);
}

TEST(Extensions, EverySignatureIsDeclaredFromPhysics) {
    const VehicleSpec base = readVehicleSpec(kVehicle);
    TestDefinition test;
    test.speed_kmh = 11;
    test.lowpass_hz = 400;
    test.obstacle.top_width_m = 0.2;
    test.obstacle.ramp_width_m = 0.05;
    for (const auto& e : extensionCatalogue()) {
        const ExtensionSignature s = e->signature(base, test);
        EXPECT_FALSE(s.channels.empty()) << e->id();
        EXPECT_FALSE(s.windows.empty()) << e->id();
        EXPECT_FALSE(s.why.empty()) << e->id();
        EXPECT_GE(s.low_hz, 0.0) << e->id();
        if (s.high_hz > 0) {
            EXPECT_GT(s.high_hz, s.low_hz) << e->id();
        }
        std::set<std::string> keys;
        for (const auto& p : e->parameters()) keys.insert(p.name);
        for (const auto& p : s.effectParameters) EXPECT_TRUE(keys.count(p)) << e->id() << ": " << p;
    }
}

TEST(Extensions, KnockBandFollowsTheContactsBounds) {
    // The rear axle assembly (axle, two hubs, two wheels) on the play's contact: f_c =
    // sqrt(k / m) / 2 pi at the stiffness bounds, band [max(40 Hz, f_c(k_lower)), 3 f_c(k_upper)].
    const VehicleSpec base = readVehicleSpec(kVehicle);
    double m = 0;
    for (const char* b : {"rear_axle", "hub_RL", "hub_RR", "wheel_RL", "wheel_RR"}) m += base.body(b).mass.mass_kg;
    const ExtensionSignature s = findExtension("rear_backlash").signature(base, TestDefinition{});
    const double kLower = 1e6, kUpper = 1e10, pi = std::acos(-1.0);
    EXPECT_NEAR(s.low_hz, std::max(40.0, std::sqrt(kLower / m) / (2 * pi)), 1e-9);
    EXPECT_NEAR(s.high_hz, 3 * std::sqrt(kUpper / m) / (2 * pi), 1e-9 * s.high_hz);
    EXPECT_EQ(s.windows.size(), 2u);
}

TEST(Extensions, SignatureChannelsFollowTheTestsSensorRoles) {
    // A test whose one rear hub sensor is "R" and whose chassis sensor is "BODY": the rear
    // play's knock is looked for on R and BODY, the tyre's flight on every hub, the battery
    // on the chassis only (no cabin sensor).
    const VehicleSpec base = readVehicleSpec(kVehicle);
    TestDefinition test;
    test.sensors = {"FL", "FR", "R", "BODY"};
    test.front_sensors = {"FL", "FR"};
    test.rear_sensors = {"R"};
    test.chassis_sensor = "BODY";
    test.cabin_sensor = "";
    EXPECT_EQ(findExtension("rear_backlash").signature(base, test).channels,
              (std::vector<std::string>{"R_az", "R_ax", "BODY_az"}));
    EXPECT_EQ(findExtension("tire_progressive").signature(base, test).channels,
              (std::vector<std::string>{"FL_az", "FR_az", "R_az"}));
    EXPECT_EQ(findExtension("battery_rattle").signature(base, test).channels,
              (std::vector<std::string>{"BODY_az", "BODY_ax"}));
    EXPECT_TRUE(findExtension("cabin_mount_nonlinear").signature(base, test).channels.empty());
}

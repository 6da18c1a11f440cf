// Each extension of the catalogue edits the vehicle the way its physics says, and the
// command-line syntax is checked.
#include "bench/extensions/model_extension.h"
#include "bench/forklift_model.h"
#include "bench/road_profile.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>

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

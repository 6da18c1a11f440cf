// The braking test against hand calculations from the vehicle file: the deceleration is
// the brake force at the rolling radius over the truck's mass with its wheels' spin
// inertia, the stopping distance follows from it and the brake's rise, and the front axle
// takes the load transfer (m a h + sum J a / r) / L, with h the height of the centre of
// mass at rest (the wheels' spin slowing down is angular momentum the ground's normal
// forces must take away too). On TMeasy tyres a locked wheel slides at the curve's sliding
// force.
#include "bench/forklift_model.h"
#include "bench/tmeasy_longitudinal.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/scratch_dir.h"
#include "common/errors.h"
#include "measurement/braking_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
const std::string kBrakingTest = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-braking-16kmh-raised-load";

/// The bundled braking test on the empty truck from 11 km/h at half demand: the front
/// tyres stay far from their adhesion limit.
TestDefinition halfBrakingFrom11() {
    TestDefinition t = readTestDefinition(kBrakingTest);
    t.payload = PayloadDefinition{};
    t.speed_kmh = 11.0;
    t.braking.demand = 0.5;
    return t;
}

/// Mean of a channel over record times [a, b].
double meanOver(const TimeHistory& h, const std::string& channel, double a, double b) {
    const Channel& c = h.get(channel);
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < h.sampleCount(); ++k)
        if (h.time_s[k] >= a && h.time_s[k] <= b) {
            sum += c.values[k];
            ++n;
        }
    return sum / n;
}

struct HandFigures {
    double deceleration_mps2, mass_kg;
};

/// a = (n_braked T / r) / (m + sum of J_spin / r^2 over the wheels).
HandFigures byHand(const VehicleSpec& v, const TestDefinition& t, double rollingRadius_m) {
    int braked = 0;
    double spin = 0;
    for (const auto& st : v.stations) {
        braked += st.axle == v.brakes.axle ? 1 : 0;
        spin += v.body(st.wheel_body).mass.inertia_kgm2[1][1] / (rollingRadius_m * rollingRadius_m);
    }
    const double force = braked * t.braking.demand * v.brakes.max_torque_N_m / rollingRadius_m;
    return {force / (v.totalMass_kg() + spin), v.totalMass_kg()};
}

}  // namespace

TEST(BrakingSimulation, DecelerationAndStoppingDistanceFollowFromTheBrakeTorque) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const TestDefinition t = halfBrakingFrom11();
    const BrakingOutcome o = simulateBrakingTest(v, t);
    const BrakingFeatures& f = o.features;
    // The rear tyres are smaller and carry other loads than the front ones: each wheel's
    // spin inertia counts at its own radius, within a few percent of the driven one's.
    const HandFigures hand = byHand(v, t, o.run.rollingRadius_m);
    EXPECT_NEAR(f.speedAtBrake_mps, 11.0 / 3.6, 1e-3);
    EXPECT_NEAR(f.meanDeceleration_mps2, hand.deceleration_mps2, 0.01 * hand.deceleration_mps2);
    // A smooth-step rise over t_r: the speed falls by a t_r / 2 and the truck covers
    // v0 t_r - 0.15 a t_r^2 during it, then v_r^2 / (2 a).
    const double a = hand.deceleration_mps2, tr = t.braking.rise_time_s, v0 = 11.0 / 3.6;
    const double vr = v0 - a * tr / 2;
    const double distance = v0 * tr - 0.15 * a * tr * tr + vr * vr / (2 * a);
    EXPECT_NEAR(f.stoppingDistance_m, distance, 0.01 * distance);
    ASSERT_TRUE(std::isfinite(f.stopTime_s));
    EXPECT_NEAR(f.stopTime_s - t.braking.start_s, tr + vr / a, 0.02 * (tr + vr / a));
}

TEST(BrakingSimulation, TheFrontAxleTakesTheLoadTransfer) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const TestDefinition t = halfBrakingFrom11();
    const BrakingOutcome o = simulateBrakingTest(v, t);
    const ForkliftModel model(v, ObstacleDefinition{});
    SimTK::State rest = o.run.equilibrium;  // built by the run's own model: realized again here
    model.system().realize(rest, SimTK::Stage::Position);
    const double h = model.matter().calcSystemMassCenterLocationInGround(rest)[2];
    const double L = v.wheelbase_m();
    // Steady braking: after the rise and the pitch it excites, before the stop.
    const double a0 = t.braking.start_s + t.braking.rise_time_s + 0.3, a1 = o.features.stopTime_s - 0.1;
    ASSERT_GT(a1 - a0, 0.7);
    const double decel = meanOver(o.run.motion, "deceleration_mps2", a0, a1);
    double front = 0, frontStatic = 0, spin = 0;
    for (const auto& st : v.stations) {
        spin += v.body(st.wheel_body).mass.inertia_kgm2[1][1] / o.run.rollingRadius_m;
        if (st.axle != "front") continue;
        for (const auto& tyre : st.tyres) front += meanOver(o.run.loads, "tyre_" + tyre.name + "_ground_Fn", a0, a1);
        for (const auto& s : o.run.statics)
            if (s.station == st.name) frontStatic += s.tyreLoad_N;
    }
    const double transfer = (v.totalMass_kg() * h + spin) * decel / L;
    // Left out: the truck dives on its tyres and its centre of mass moves forward by about
    // h times the pitch angle (1 mm here, some 1 % of the transfer).
    EXPECT_NEAR(front - frontStatic, transfer, 0.02 * transfer);
}

TEST(BrakingSimulation, APayloadAddsItsWeightToTheStatics) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    TestDefinition t = readTestDefinition(kBrakingTest);
    t.record_length_s = 1.0;  // the statics are all this needs
    const BrakingOutcome o = simulateBrakingTest(v, t);
    double tyres = 0;
    for (const auto& s : o.run.statics) tyres += s.tyreLoad_N;
    EXPECT_NEAR(tyres, (v.totalMass_kg() + t.payload.mass_kg) * v.gravity_mps2, 1.0);
}

TEST(BrakingSimulation, NeedsTheVehiclesBrakes) {
    VehicleSpec v = readVehicleSpec(kVehicle);
    v.brakes = BrakeSpec{};
    try {
        simulateBrakingTest(v, halfBrakingFrom11());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("brakes"), std::string::npos) << e.what();
    }
}

TEST(BrakingSimulation, ABumpTestIsNoBrakingTest) {
    const TestDefinition bump = readTestDefinition(std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh");
    EXPECT_THROW(simulateBrakingTest(readVehicleSpec(kVehicle), bump), InputError);
}

TEST(BrakingSimulation, LockedWheelsSlideAtTMeasysSlidingForce) {
    // The Traigo 80 on its TMeasy tyres, with brakes strong enough to lock the front wheels.
    const auto dir = std::filesystem::path(testing_scratch::scratchDir("braking_tmeasy"));
    std::filesystem::remove_all(dir);
    std::filesystem::copy(std::filesystem::path(kVehicle).parent_path(), dir, std::filesystem::copy_options::recursive);
    nlohmann::json vehicle = readJsonFile(kVehicle);
    vehicle["tyre_contacts"] = "tyre-contacts-tmeasy.json";
    vehicle["brakes"]["max_torque_N_m"] = 40e3;
    writeJsonFile((dir / "vehicle.json").string(), vehicle);
    const VehicleSpec v = readVehicleSpec((dir / "vehicle.json").string());
    TestDefinition t = halfBrakingFrom11();
    t.braking.demand = 1.0;
    const BrakingOutcome o = simulateBrakingTest(v, t);
    ASSERT_TRUE(std::isfinite(o.features.stopTime_s));
    // While sliding (after the rise, before the last of the speed), each front tyre's
    // fore-aft force is the sliding force of TMeasy's curve at its load of the moment.
    const double a0 = t.braking.start_s + t.braking.rise_time_s + 0.2, a1 = o.features.stopTime_s - 0.2;
    ASSERT_GT(a1, a0);
    int checked = 0;
    for (const auto& st : v.stations) {
        if (st.axle != "front") continue;
        const TmeasyLongitudinalSpec& law = v.contacts.at("front").ground.tmeasy_longitudinal;
        for (const auto& tyre : st.tyres) {
            const Channel& fn = o.run.loads.get("tyre_" + tyre.name + "_ground_Fn");
            const Channel& ft = o.run.loads.get("tyre_" + tyre.name + "_ground_Ft");
            for (std::size_t k = 0; k < o.run.loads.sampleCount(); ++k) {
                if (o.run.loads.time_s[k] < a0 || o.run.loads.time_s[k] > a1) continue;
                const double sliding = calcTmeasyCurve(law, fn.values[k]).slidingForce_N;
                EXPECT_NEAR(-ft.values[k], sliding, 0.01 * sliding) << tyre.name << " at " << o.run.loads.time_s[k];
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000);
    std::filesystem::remove_all(dir);
}

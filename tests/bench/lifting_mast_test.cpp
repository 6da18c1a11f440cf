// The duplex lift against hand calculations on the vehicle file's box parts: the static lift
// pressure and chain tension through the 2:1 chain, the held column's frequency with the
// lifted mass as the cylinder sees it, an end-stop hit's energy balance, and a lift cycle's
// chain ratio, lifting speed and chains.
#include "bench/end_stop.h"
#include "bench/forklift_model.h"
#include "bench/interface_loads.h"
#include "bench/mast_lift_spec.h"
#include "bench/modal_analysis.h"
#include "bench/payload.h"
#include "bench/static_equilibrium.h"
#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "measurement/braking_simulation.h"
#include "measurement/lift_cycle_simulation.h"
#include "measurement/simulation.h"
#include "tests/support/triplex_vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace forkbench;
using namespace SimTK;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";

/// The Traigo 80's file with its lift running; optionally the chassis welded to ground, the
/// chains made stiff, the seals and rollers frictionless.
VehicleSpec liftingTraigo(bool weldChassis = false, bool stiffChains = false) {
    nlohmann::json doc = readJsonFile(kVehicle);
    doc["mast"]["lift"]["model"] = "duplex";
    if (weldChassis)
        // By index: SimTK's catch-all operator!= (using namespace SimTK) captures the
        // iterators' comparison of a range-for over a json array.
        for (std::size_t k = 0; k < doc["joints"].size(); ++k)
            if (doc["joints"][k]["child"] == "chassis") doc["joints"][k]["type"] = "weld";
    if (stiffChains) {
        doc["mast"]["lift"]["chain"]["axial_stiffness_N"] = 1e11;
        doc["mast"]["lift"]["lift_cylinder"]["seal_damping_N_s_per_m"] = 0.0;
        // Ringing by a millimetre per second the rollers' regularised friction would act as a
        // viscous damper of mu N / v_reg.
        doc["mast"]["lift"].erase("roller_friction");
    }
    return readVehicleSpecText(doc.dump(), kVehicle);
}

/// The box parts' masses of the named bodies [kg].
double boxMass(const VehicleSpec& v, std::initializer_list<const char*> bodies) {
    double m = 0;
    for (const char* name : bodies)
        for (const SolidPart& p : v.body(name).parts) m += p.mass_kg;
    return m;
}

double pistonArea(const VehicleSpec& v) { return v.mast.lift.cylinder.piston_area_m2; }

/// A 2 t payload on the forks (the bundled lift cycle's).
PayloadDefinition twoTonnes() {
    PayloadDefinition load;
    load.mass_kg = 2000;
    load.com_m = {1.32, 0, 0.64};
    load.inertia_kgm2 = {333, 407, 407};
    return load;
}

}  // namespace

TEST(LiftingMast, ItsFixedLiftIsTheWeldedMastExactly) {
    // The stages split fore-aft from one box: welded they have that box's mass properties,
    // so the study's model is unchanged: 1,450 kg, COM x 0.45 m, Iyy of a 0.35 x 2.45 m box.
    const VehicleSpec v = readVehicleSpec(kVehicle);
    EXPECT_FALSE(v.mast.lift.runs());
    const forkbench::MassProperties& o = v.body("mast").mass;
    const forkbench::MassProperties& i = v.body("inner_mast").mass;
    const double m = o.mass_kg + i.mass_kg, x = (o.mass_kg * o.com_m[0] + i.mass_kg * i.com_m[0]) / m;
    EXPECT_NEAR(m, 1450, 1e-9);
    EXPECT_NEAR(x, 0.45, 1e-12);
    const double Iyy = o.inertia_kgm2[1][1] + i.inertia_kgm2[1][1] + o.mass_kg * std::pow(o.com_m[0] - x, 2) +
                       i.mass_kg * std::pow(i.com_m[0] - x, 2);
    EXPECT_NEAR(Iyy, 1450 * (0.35 * 0.35 + 2.45 * 2.45) / 12, 1e-6);
}

TEST(LiftingMast, TheCylindersHoldTheStagePlusTwiceTheCarriageAndTheChainsTheCarriage) {
    for (double height : {0.0, 1.2}) {
        VehicleSpec v = withPayload(liftingTraigo(), twoTonnes(), "test.json: payload");
        v.mast.lift.start_height_m = height;
        const ForkliftModel model(v, ObstacleDefinition{});
        ASSERT_TRUE(model.lift().runs);
        EquilibriumResult eq = calcStaticEquilibrium(model);
        model.system().realize(eq.state, Stage::Acceleration);
        const double g = v.gravity_mps2;
        const double Wc = (boxMass(v, {"carriage", "forks"}) + 2000) * g, Ws = boxMass(v, {"inner_mast"}) * g;
        const double handPressure = (Ws + 2 * Wc) / 2 / pistonArea(v);  // two cylinders
        // At rest the chassis pitches by a fraction of a degree: cos 0.5 deg = 0.99996.
        for (const auto& c : model.lift().cylinders)
            EXPECT_NEAR(c.read(eq.state).pressure_Pa, handPressure, 0.002 * handPressure) << height;
        for (const auto& c : model.lift().chains)
            EXPECT_NEAR(c.force->read(eq.state).tension_N, Wc / 2, 0.002 * Wc / 2) << height;
        // The carriage where it was put: the start height less nothing but the chains' play.
        const MobilizedBody& stage = model.matter().getMobilizedBody(model.lift().stage);
        const MobilizedBody& carriage = model.matter().getMobilizedBody(model.lift().carriage);
        const double lift = stage.getOneQ(eq.state, MobilizerQIndex(0)) + carriage.getOneQ(eq.state, MobilizerQIndex(0));
        EXPECT_NEAR(lift, height, 2e-3) << height;
    }
}

TEST(LiftingMast, TheHeldColumnRingsWithTheLiftedMassAsTheCylinderSeesIt) {
    // Chassis held, chains stiff, no seal friction: the stage on two columns of k = A^2 beta / V
    // each, the carriage riding twice as fast through the chains: m_eff = m_s + 4 m_c.
    const double height = 0.8;
    VehicleSpec v = liftingTraigo(true, true);
    v.mast.lift.start_height_m = height;
    const ForkliftModel model(v, ObstacleDefinition{});
    State s = calcStaticEquilibrium(model).state;
    model.system().realize(s, Stage::Velocity);
    const double x = model.lift().cylinders[0].read(s).extension_m;
    const MobilizedBody& stage = model.matter().getMobilizedBody(model.lift().stage);
    const MobilizedBody& carriage = model.matter().getMobilizedBody(model.lift().carriage);
    stage.setOneU(s, MobilizerUIndex(0), 1e-3);
    carriage.setOneU(s, MobilizerUIndex(0), 1e-3);  // in the stage: 2e-3 m/s up the mast
    RungeKuttaMersonIntegrator integ(model.system());
    integ.setAccuracy(1e-8);
    TimeStepper stepper(model.system(), integ);
    stepper.initialize(s);
    std::vector<double> crossings;
    double previous = 1e-3, tPrevious = 0;
    for (double t = 2e-4; t <= 0.5; t += 2e-4) {
        stepper.stepTo(t);
        const double u = stage.getOneU(integ.getState(), MobilizerUIndex(0));
        if (previous < 0 && u >= 0) crossings.push_back(tPrevious + (t - tPrevious) * (-previous) / (u - previous));
        previous = u;
        tPrevious = t;
    }
    ASSERT_GE(crossings.size(), 4u);
    const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const HydraulicCylinderSpec& c = v.mast.lift.cylinder;
    const double A = c.piston_area_m2, V = c.dead_volume_m3 + A * x;
    const double mEff = boxMass(v, {"inner_mast"}) + 4 * boxMass(v, {"carriage", "forks"});
    const double hand_hz = std::sqrt(2 * A * A * c.bulk_modulus_Pa / V / mEff) / (2 * Pi);
    EXPECT_NEAR(1 / period, hand_hz, 0.01 * hand_hz);
    // Near 11 Hz at 0.8 m: the figure the README quotes.
    EXPECT_GT(hand_hz, 5.0);
    // The mode table labels it (the seals' friction off, the chains' damping light).
    int found = 0;
    for (const Mode& m : calcModes(linearise(model, calcStaticEquilibrium(model).state))) {
        if (m.label != "mast_lift") continue;
        ++found;
        EXPECT_NEAR(m.undamped_hz, hand_hz, 0.01 * hand_hz);
    }
    EXPECT_EQ(found, 1);
}

TEST(EndStop, AHitAbsorbsTheKineticEnergyItTakesAway) {
    // A 3 t slide without gravity, friction or hydraulics runs into its bottom stop at
    // 0.3 m/s and rebounds: what the stop absorbed is the kinetic energy lost, and a stop
    // without damping gives it all back.
    for (double damping : {2e5, 0.0}) {
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        MobilizedBody::Slider slide(matter.Ground(), Transform(), Body::Rigid(SimTK::MassProperties(3000, Vec3(0), UnitInertia(1))),
                                    Transform());
        EndStopSpec law{5e7, 1.0, damping, 2e-3};
        auto* stop = new EndStop(forces, slide, -0.005, 1.0, law);
        Force::Custom(forces, stop);
        system.realizeTopology();
        State s = system.getDefaultState();
        slide.setOneU(s, MobilizerUIndex(0), -0.3);
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-9);
        TimeStepper stepper(system, integ);
        stepper.initialize(s);
        stepper.stepTo(0.2);  // 17 ms to the stop, a hit of 2 pi sqrt(m / k) / 2 = 24 ms
        const State& after = integ.getState();
        system.realize(after, Stage::Velocity);
        const double vOut = slide.getOneU(after, MobilizerUIndex(0));
        EXPECT_GT(vOut, 0.0) << "rebounds";
        EXPECT_EQ(stop->read(after).force_N, 0.0) << "left the stop";
        const double lost = 0.5 * 3000 * (0.3 * 0.3 - vOut * vOut);
        if (damping > 0) {
            EXPECT_GT(lost, 0.2 * 0.5 * 3000 * 0.09);
            EXPECT_NEAR(stop->read(after).absorbed_J, lost, 0.01 * lost);
        } else {
            EXPECT_NEAR(vOut, 0.3, 1e-5);
            EXPECT_NEAR(stop->read(after).absorbed_J, 0.0, 1e-6);
        }
    }
}

TEST(LiftCycle, TheCarriageRisesTwiceAsFastAsTheStageAtTheValvesFlowAndTheChainsStayTaut) {
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lift-cycle-2t");
    const VehicleSpec vehicle = readVehicleSpec(kVehicle);
    const LiftCycleOutcome o = simulateLiftCycle(vehicle, test);
    const LiftCycleFeatures& f = o.features;
    EXPECT_NEAR(f.chainRatio, 2.0, 0.01);
    EXPECT_NEAR(f.startPressure_Pa, f.staticPressureHand_Pa, 0.002 * f.staticPressureHand_Pa);
    // Lifting steadily at full command: A p = the static push + the rollers' friction
    // mu (N_s + N_c) / 2 (tests/bench/roller_friction_test.cpp) + c v_s, and the stage's
    // speed v_s = Q_max sqrt((p_s - p) / dp_N) / A; solved by fixed-point iteration. The
    // carriage rises at 2 v_s.
    const HydraulicCylinderSpec& c = vehicle.mast.lift.cylinder;
    const double A = c.piston_area_m2;
    const double g = vehicle.gravity_mps2;
    const TimeHistory& h = o.run.loads;
    const std::size_t k1 = 3000, k2 = 4000;  // 3 to 4 s: the valve fully open since 1 s
    double rollerLoads = 0;
    for (const char* slide : {"stage", "carriage"})
        for (const char* pair : {"lower", "upper"})
            for (const char* axis : {"Fx", "Fy"})
                rollerLoads += std::abs(h.get(std::string(slide) + "_rollers_" + pair + "_" + axis).values[(k1 + k2) / 2]);
    const double friction = vehicle.mast.lift.roller_friction.coefficient * rollerLoads / 2;
    const double push =
        ((boxMass(vehicle, {"inner_mast"}) + 2 * (boxMass(vehicle, {"carriage", "forks"}) + 2000)) * g) / 2 + friction;
    double v = 0;
    for (int i = 0; i < 50; ++i) v = calcValveFlow(c, 1.0, (push + c.seal_damping_N_s_per_m * v) / A) / A;
    const std::vector<double>& lift = h.get("carriage_lift_m").values;
    const double carriageSpeed = (lift[k2] - lift[k1]) / (h.time_s[k2] - h.time_s[k1]);
    EXPECT_NEAR(carriageSpeed, 2 * v, 0.01 * 2 * v);
    // The chains never slacken: the load they hold swings by the lift's accelerations only.
    const double Tstatic = (boxMass(vehicle, {"carriage", "forks"}) + 2000) * g / 2;
    EXPECT_GT(f.minChainTension_N, 0.5 * Tstatic);
    EXPECT_LT(f.maxChainTension_N, 1.5 * Tstatic);
    // Lifted and lowered: the end height is the lift less the lowering.
    EXPECT_GT(f.maxLift_m, 1.0);
    EXPECT_LT(f.endLift_m, f.maxLift_m - 0.3);
    EXPECT_EQ(f.peakStopForce_N, 0.0) << "no end reached";
}

TEST(LiftCycle, LoweringOntoTheEndStopTheStopTakesTheLoadAndAbsorbsTheHit) {
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lowering-onto-stop-2t");
    const LiftCycleOutcome o = simulateLiftCycle(readVehicleSpec(kVehicle), test);
    const LiftCycleFeatures& f = o.features;
    const TimeHistory& h = o.run.loads;
    // After the hit the stage rests on its bottom stop: the stop carries the stage and both
    // chain strands (the column is drained). The hit sets the truck rocking on its tyres, so
    // the stop's load swings about that weight: its mean over the last 1.5 s.
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const double g = v.gravity_mps2;
    const double Wc = (boxMass(v, {"carriage", "forks"}) + 2000) * g, Ws = boxMass(v, {"inner_mast"}) * g;
    const std::vector<double>& stop = h.get("stage_stop_F").values;
    const std::size_t from = stop.size() - 1500;
    double mean = 0;
    for (std::size_t k = from; k < stop.size(); ++k) mean += stop[k] / 1500.0;
    EXPECT_NEAR(mean, Ws + 2 * Wc, 0.03 * (Ws + 2 * Wc));
    EXPECT_LT(h.get("lift_L_p").values.back(), 0.05 * f.staticPressureHand_Pa);
    EXPECT_GT(f.peakStopForce_N, Ws + 2 * Wc) << "the hit exceeds the static load";
    EXPECT_GT(f.stopsAbsorbed_J, 0.0);
    EXPECT_GT(f.minChainTension_N, 0.0) << "the chains stay taut through the hit";
}

namespace {

/// The InputError message of reading the Traigo 80's file with one edit of its lift.
std::string liftError(const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = readJsonFile(kVehicle);
    edit(doc["mast"]["lift"]);
    try {
        readVehicleSpecText(doc.dump(), kVehicle);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(LiftingMastFile, BadLiftDataNameTheFieldAndTheRange) {
    std::string msg = liftError([](nlohmann::json& l) { l["lift_cylinder"]["stroke_m"] = 1.2; });
    EXPECT_NE(msg.find("mast.lift.lift_cylinders[0] \"lift_L\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside its stroke"), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["lift_cylinders"][1]["rod_point_m"] = {0.6, -0.45, 2.7}; });
    EXPECT_NE(msg.find("along the mast's axis"), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["stage"] = "carriage"; });
    EXPECT_NE(msg.find("mast.lift.stage"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected on \"mast\""), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["stage_travel_m"] = {0.1, 1.6}; });
    EXPECT_NE(msg.find("mast.lift.stage_travel_m"), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["chains"][0]["sheave_m"] = {0.6, 0.3, 0.5}; });
    EXPECT_NE(msg.find("mast.lift.chains[0] \"chain_L\""), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["stage_rollers"][0]["on"] = "chassis"; });
    EXPECT_NE(msg.find("mast.lift.stage_rollers"), std::string::npos) << msg;
    msg = liftError([](nlohmann::json& l) { l["chain"]["axial_stiffness_N"] = -1; });
    EXPECT_NE(msg.find("mast.lift.chain.axial_stiffness_N"), std::string::npos) << msg;
}

TEST(LiftingMastFile, ATestsLiftMustFitTheVehicle) {
    TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lift-cycle-2t");
    test.lift.start_height_m = 3.5;  // beyond 2 x 1.65 m
    try {
        withTestLift(readVehicleSpec(kVehicle), test, 2.6);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lift.start_height_m"), std::string::npos) << e.what();
    }
    // A bump test without a lift block keeps the file's fixed lift; with one, the lift runs
    // at its height, the valve closed.
    TestDefinition bump = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    EXPECT_FALSE(withTestLift(readVehicleSpec(kVehicle), bump, 2.6).mast.lift.runs());
    bump.lift.given = true;
    bump.lift.start_height_m = 1.0;
    const VehicleSpec raised = withTestLift(readVehicleSpec(kVehicle), bump, 2.6);
    EXPECT_TRUE(raised.mast.lift.runs());
    EXPECT_DOUBLE_EQ(raised.mast.lift.start_height_m, 1.0);
    EXPECT_TRUE(raised.mast.lift.valve.time_s.empty());
    // A vehicle without a lift cannot run a lift cycle.
    nlohmann::json doc = readJsonFile(kVehicle);
    doc["mast"].erase("lift");
    EXPECT_THROW(withTestLift(readVehicleSpecText(doc.dump(), kVehicle), test, 2.6), InputError);
}

TEST(LiftCycle, BrakingWithTheLoadRaisedOnTheLiftStopsAsTheWeldedLoadAndSwingsOnTheColumns) {
    // The same truck, load and brakes: the mechanism moves the load by millimetres, so the
    // stop is the welded load's within 1 %; at rest the columns hold 4 t by the hand statics,
    // and braking swings their pressure about it (the load pitches forward on the chains).
    const VehicleSpec vehicle = readVehicleSpec(kVehicle);
    const BrakingOutcome lift =
        simulateBrakingTest(vehicle, readTestDefinition(kData + "/tests/traigo80-braking-16kmh-lift-raised"));
    const BrakingOutcome welded =
        simulateBrakingTest(vehicle, readTestDefinition(kData + "/tests/traigo80-braking-16kmh-raised-load"));
    EXPECT_NEAR(lift.features.stoppingDistance_m, welded.features.stoppingDistance_m,
                0.01 * welded.features.stoppingDistance_m);
    const double g = vehicle.gravity_mps2;
    const double push = (boxMass(vehicle, {"inner_mast"}) + 2 * (boxMass(vehicle, {"carriage", "forks"}) + 4000)) * g / 2;
    const std::vector<double>& p = lift.run.loads.get("lift_L_p").values;
    EXPECT_NEAR(p.front(), push / pistonArea(vehicle), 0.002 * push / pistonArea(vehicle));
    const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
    EXPECT_LT(*lo, 0.95 * p.front());
    EXPECT_GT(*hi, 1.05 * p.front());
    EXPECT_NEAR(lift.run.loads.get("carriage_lift_m").values.front(), 1.36, 2e-3);
}

TEST(LiftCycle, TheForksHangTheirWeightAndThePayloadsOnTheCarriage) {
    // At rest before the valve opens, the forks' mount carries the forks and the payload:
    // Fz = -W on the carriage, and My = W dx about the mount, dx the combined centre of mass
    // ahead of it (box parts and the test's payload).
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lift-cycle-2t");
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const LiftCycleOutcome o = simulateLiftCycle(v, test);
    const double g = v.gravity_mps2;
    double m = test.payload.mass_kg, mx = test.payload.mass_kg * test.payload.com_m[0];
    for (const SolidPart& p : v.body("forks").parts) {
        m += p.mass_kg;
        mx += p.mass_kg * p.center_m[0];
    }
    double mountX = NAN;
    for (const JointSpec& j : v.joints)
        if (j.child == "forks") mountX = j.location_m[0];
    const TimeHistory& h = o.run.loads;
    EXPECT_NEAR(h.get("forks_Fz").values.front(), -m * g, 1e-3 * m * g);
    EXPECT_NEAR(h.get("forks_My").values.front(), m * g * (mx / m - mountX), 1e-3 * m * g);
    EXPECT_NEAR(h.get("forks_Fx").values.front(), 0.0, 1e-3 * m * g);
}

TEST(LiftCycle, OverTheBumpTheRaisedLoadOnTheRunningLiftStaysWithinTheReliefAndItsChainsOnlyPull) {
    // 4 t at 2 m on the closed valve: at rest the column holds the hand statics, (W_s + 2 W_c)
    // / (n A); over the bump the load may unload its column (a void, zero gauge) and its
    // chains (never below zero), and slamming back it is capped by the relief valve (its flow
    // K_r (p - p_relief) through the closed column: within a few per cent of p_relief).
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-bump-11kmh-lift-raised");
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const SimulationOutcome o = simulateBumpTest(v, test);
    const TimeHistory& h = o.run.loads;
    const double g = v.gravity_mps2;
    const double Wc = (boxMass(v, {"carriage", "forks"}) + test.payload.mass_kg) * g, Ws = boxMass(v, {"inner_mast"}) * g;
    const double n = static_cast<double>(v.mast.lift.cylinders.size());
    const double hand = (Ws + 2 * Wc) / (n * pistonArea(v));
    EXPECT_NEAR(h.get("lift_L_p").values.front(), hand, 0.005 * hand);
    for (const char* cylinder : {"lift_L_p", "lift_R_p"}) {
        const std::vector<double>& p = h.get(cylinder).values;
        EXPECT_GE(*std::min_element(p.begin(), p.end()), 0.0) << cylinder;
        EXPECT_LE(*std::max_element(p.begin(), p.end()), 1.05 * v.mast.lift.cylinder.relief_pressure_Pa) << cylinder;
    }
    for (const char* chain : {"chain_L_T", "chain_R_T"}) {
        const std::vector<double>& t = h.get(chain).values;
        EXPECT_GE(*std::min_element(t.begin(), t.end()), 0.0) << chain;
    }
    // The closed valve holds the load's height to within the columns' and chains' give.
    const std::vector<double>& lift = h.get("carriage_lift_m").values;
    EXPECT_NEAR(*std::min_element(lift.begin(), lift.end()), test.lift.start_height_m, 0.1);
    EXPECT_NEAR(*std::max_element(lift.begin(), lift.end()), test.lift.start_height_m, 0.1);
}

namespace {

/// The linearised modes of `vehicle` set up as for the test in `folder` (its payload and
/// lift), about the static equilibrium.
std::vector<Mode> modesWithTheTestsLoad(const VehicleSpec& vehicle, const std::string& folder) {
    const TestDefinition test = readTestDefinition(folder);
    const ForkliftModel model(withTestLift(withPayload(vehicle, test.payload, folder), test, 0.0), test.obstacle);
    return calcModes(linearise(model, calcStaticEquilibrium(model).state));
}

const Mode& labelled(const std::vector<Mode>& modes, const std::string& label) {
    for (const Mode& m : modes)
        if (m.label == label) return m;
    throw std::runtime_error("no mode labelled " + label);
}

}  // namespace

TEST(LiftingMast, WithTheLoadRaisedTheBodyLabelsStayOnTheTrucksResonancesAndTheLiftsOnItsColumns) {
    // 4 t at 2 m: the load holds much of the truck's roll and pitch inertia, so a body label
    // must weigh the whole truck's rigid motion, not the chassis' alone; on the running lift
    // the load also bounces on its columns against the truck.
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const std::vector<Mode> empty = calcModes(linearise(ForkliftModel(v, ObstacleDefinition{}),
                                                        calcStaticEquilibrium(ForkliftModel(v, ObstacleDefinition{})).state));
    const std::vector<Mode> welded = modesWithTheTestsLoad(v, kData + "/tests/traigo80-bump-11kmh-raised-load");
    const std::vector<Mode> running = modesWithTheTestsLoad(v, kData + "/tests/traigo80-bump-11kmh-lift-raised");
    for (const auto* modes : {&empty, &welded, &running})
        for (const Mode& m : *modes) {
            // A label names a resonance: below 1/sqrt(2) of critical damping only.
            if (m.label != "other") {
                EXPECT_LT(m.damping_ratio, 1 / std::sqrt(2.0)) << m.label << " " << m.frequency_hz;
            }
        }
    for (const auto* modes : {&welded, &running}) {
        // The raised load's height takes roll stiffness (m g h) and adds roll inertia: the
        // loaded truck rolls lower than the empty one; likewise it pitches and bounces lower.
        for (const char* body : {"roll", "pitch", "bounce"})
            EXPECT_LT(labelled(*modes, body).frequency_hz, labelled(empty, body).frequency_hz) << body;
    }
    // The columns in series with the tyres: the running lift's truck bounce lies below the
    // welded load's, and the column mode (stage and carriage moving together, the load
    // against the truck) above it, while the chains' mode (stage against carriage) is not it.
    const Mode& column = labelled(running, "mast_lift");
    EXPECT_LT(labelled(running, "bounce").frequency_hz, labelled(welded, "bounce").frequency_hz);
    EXPECT_GT(column.frequency_hz, labelled(welded, "bounce").frequency_hz);
    EXPECT_GT(column.shape.at("lift_stage") * column.shape.at("lift_carriage"), 0.0);
}

namespace {

nlohmann::json triplexTraigoJson() { return testing_vehicles::triplexTraigoJson(kVehicle); }

VehicleSpec triplexTraigo() { return readVehicleSpecText(triplexTraigoJson().dump(), kVehicle); }

}  // namespace

TEST(TriplexLift, ItsCylindersHoldTheStagesByTheRatesTheyRiseAtAndEachChainSetItsHungLoad) {
    // Virtual work: the cylinders push the middle stage (rate 1), the inner stage rises twice
    // as fast, the carriage three times: n F = W_m + 2 W_s + 3 W_c. The carriage's chains hold
    // W_c, the inner stage's chains the inner stage and the carriage chains' sheave: W_s + 2 W_c.
    for (double height : {0.4, 2.5}) {
        VehicleSpec v = withPayload(triplexTraigo(), twoTonnes(), "test.json: payload");
        v.mast.lift.model = LiftModel::Triplex;
        v.mast.lift.start_height_m = height;
        const ForkliftModel model(v, ObstacleDefinition{});
        ASSERT_TRUE(model.lift().runs && model.lift().triplex);
        EquilibriumResult eq = calcStaticEquilibrium(model);
        model.system().realize(eq.state, Stage::Acceleration);
        const double g = v.gravity_mps2;
        const double Wc = (boxMass(v, {"carriage", "forks"}) + 2000) * g, Ws = boxMass(v, {"inner_mast"}) * g,
                     Wm = boxMass(v, {"middle_mast"}) * g;
        const double hand = (Wm + 2 * Ws + 3 * Wc) / 2 / pistonArea(v);
        for (const auto& c : model.lift().cylinders) EXPECT_NEAR(c.read(eq.state).pressure_Pa, hand, 0.002 * hand) << height;
        for (const auto& c : model.lift().chains) EXPECT_NEAR(c.force->read(eq.state).tension_N, Wc / 2, 0.002 * Wc / 2) << height;
        ASSERT_EQ(model.lift().stageChains.size(), 2u);
        for (const auto& c : model.lift().stageChains)
            EXPECT_NEAR(c.force->read(eq.state).tension_N, (Ws + 2 * Wc) / 2, 0.002 * (Ws + 2 * Wc) / 2) << height;
        // The carriage where it was put, less the chains' settling.
        const MobilizedBody& m = model.matter().getMobilizedBody(model.lift().middle);
        const MobilizedBody& s = model.matter().getMobilizedBody(model.lift().stage);
        const MobilizedBody& c = model.matter().getMobilizedBody(model.lift().carriage);
        const double lift = m.getOneQ(eq.state, MobilizerQIndex(0)) + s.getOneQ(eq.state, MobilizerQIndex(0)) +
                            c.getOneQ(eq.state, MobilizerQIndex(0));
        EXPECT_NEAR(lift, height, 0.01) << height;
    }
}

TEST(TriplexLift, TheCarriageRisesThreeTimesAsFastAsTheMiddleStageAtTheValvesFlow) {
    // The bundled lift cycle on the triplex: the chain ratio 3, the pressure at rest the hand
    // statics, and lifting steadily at full command the carriage at 3 v_m with v_m the
    // cylinders' speed at the valve's flow for A p = the static push + the rollers' friction
    // mu (N_m + N_s + N_c) / n (every slide moves at v_m in its guide) + c v_m.
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lift-cycle-2t");
    const VehicleSpec vehicle = triplexTraigo();
    const LiftCycleOutcome o = simulateLiftCycle(vehicle, test);
    const LiftCycleFeatures& f = o.features;
    EXPECT_NEAR(f.chainRatio, 3.0, 0.015);
    EXPECT_EQ(f.designChainRatio, 3.0);
    EXPECT_NEAR(f.startPressure_Pa, f.staticPressureHand_Pa, 0.002 * f.staticPressureHand_Pa);
    const double g = vehicle.gravity_mps2;
    const double hand = (boxMass(vehicle, {"middle_mast"}) + 2 * boxMass(vehicle, {"inner_mast"}) +
                         3 * (boxMass(vehicle, {"carriage", "forks"}) + 2000)) * g / 2 / pistonArea(vehicle);
    EXPECT_NEAR(f.staticPressureHand_Pa, hand, 1e-9 * hand);
    const HydraulicCylinderSpec& c = vehicle.mast.lift.cylinder;
    const double A = c.piston_area_m2;
    const TimeHistory& h = o.run.loads;
    const std::size_t k1 = 3000, k2 = 4000;  // 3 to 4 s: the valve fully open since 1 s
    double rollerLoads = 0;
    for (const char* slide : {"middle", "stage", "carriage"})
        for (const char* pair : {"lower", "upper"})
            for (const char* axis : {"Fx", "Fy"})
                rollerLoads += std::abs(h.get(std::string(slide) + "_rollers_" + pair + "_" + axis).values[(k1 + k2) / 2]);
    const double push = hand * A + vehicle.mast.lift.roller_friction.coefficient * rollerLoads / 2;
    double v = 0;
    for (int i = 0; i < 50; ++i) v = calcValveFlow(c, 1.0, (push + c.seal_damping_N_s_per_m * v) / A) / A;
    const std::vector<double>& lift = h.get("carriage_lift_m").values;
    EXPECT_NEAR((lift[k2] - lift[k1]) / (h.time_s[k2] - h.time_s[k1]), 3 * v, 0.01 * 3 * v);
    EXPECT_GT(f.minChainTension_N, 0.0);  // every chain, both sets, stays taut
    EXPECT_GT(f.maxLift_m, 1.0);
    EXPECT_LT(f.endLift_m, f.maxLift_m - 0.3);
}

TEST(TriplexLift, ItsDataMustHangTheStagesInOrder) {
    auto error = [](const std::function<void(nlohmann::json&)>& edit) {
        nlohmann::json doc = triplexTraigoJson();
        edit(doc);
        try {
            readVehicleSpecText(doc.dump(), kVehicle);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    std::string msg = error([](nlohmann::json& d) { d["mast"]["lift"]["model"] = "duplex"; });
    EXPECT_NE(msg.find("mast.lift.model"), std::string::npos) << msg;
    msg = error([](nlohmann::json& d) { d["mast"]["lift"].erase("middle_stage"); });
    EXPECT_NE(msg.find("mast.lift"), std::string::npos) << msg;  // the inner stage hangs on no mast joint
    msg = error([](nlohmann::json& d) { d["mast"]["lift"]["middle_stage"]["chains"][0]["sheave_m"] = {0.45, 0.35, 1.2}; });
    EXPECT_NE(msg.find("mast.lift.middle_stage.chains[0] \"stage_chain_L\""), std::string::npos) << msg;
    msg = error([](nlohmann::json& d) { d["mast"]["lift"]["middle_stage"]["travel_m"] = {0.1, 1.0}; });
    EXPECT_NE(msg.find("mast.lift.middle_stage.travel_m"), std::string::npos) << msg;
}

TEST(TriplexLift, OverTheBumpItsRaisedLoadRestsOnTheHandStaticsAndEveryChainOnlyPulls) {
    // The bundled raised-load bump (4 t at 2 m, valve closed) on the triplex: at rest the
    // column holds (W_m + 2 W_s + 3 W_c) / (n A); over the bump every chain of both sets stays
    // at or above zero and the load keeps its height to within the columns' and chains' give.
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-bump-11kmh-lift-raised");
    const VehicleSpec v = triplexTraigo();
    const SimulationOutcome o = simulateBumpTest(v, test);
    const TimeHistory& h = o.run.loads;
    const double g = v.gravity_mps2;
    const double Wc = (boxMass(v, {"carriage", "forks"}) + test.payload.mass_kg) * g;
    const double hand = (boxMass(v, {"middle_mast"}) * g + 2 * boxMass(v, {"inner_mast"}) * g + 3 * Wc) /
                        (static_cast<double>(v.mast.lift.cylinders.size()) * pistonArea(v));
    EXPECT_NEAR(h.get("lift_L_p").values.front(), hand, 0.005 * hand);
    for (const char* chain : {"chain_L_T", "chain_R_T", "stage_chain_L_T", "stage_chain_R_T"}) {
        const std::vector<double>& t = h.get(chain).values;
        EXPECT_GE(*std::min_element(t.begin(), t.end()), 0.0) << chain;
    }
    const std::vector<double>& lift = h.get("carriage_lift_m").values;
    EXPECT_NEAR(*std::min_element(lift.begin(), lift.end()), test.lift.start_height_m, 0.1);
    EXPECT_NEAR(*std::max_element(lift.begin(), lift.end()), test.lift.start_height_m, 0.1);
    EXPECT_EQ(labelled(o.modes, "mast_lift").shape.count("lift_middle"), 1u);
}

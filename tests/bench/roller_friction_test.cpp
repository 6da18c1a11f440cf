// The guide rollers' friction against hand calculations: a slide coasting to rest on rollers
// that carry its weight across it (the stopping distance v^2 / (2 mu g) and the work
// dissipated), and the lift cylinders' pressure during a steady lift, raised by the friction
// of both slides through the chains.
#include "bench/forklift_model.h"
#include "bench/roller_friction.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "measurement/lift_cycle_simulation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;
using namespace SimTK;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";

double meanOver(const TimeHistory& h, const std::string& channel, double from_s, double to_s) {
    const std::vector<double>& v = h.get(channel).values;
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
        if (h.time_s[k] >= from_s && h.time_s[k] <= to_s) {
            sum += v[k];
            ++n;
        }
    return sum / n;
}

/// The mean over [from, to] of the sum of a slide's roller load magnitudes.
double rollerLoadSum(const TimeHistory& h, const std::string& slide, double from_s, double to_s) {
    double sum = 0;
    for (const char* pair : {"lower", "upper"})
        for (const char* axis : {"Fx", "Fy"}) {
            const std::vector<double>& v = h.get(slide + "_rollers_" + pair + "_" + axis).values;
            double s = 0;
            int n = 0;
            for (std::size_t k = 0; k < v.size(); ++k)
                if (h.time_s[k] >= from_s && h.time_s[k] <= to_s) {
                    s += std::abs(v[k]);
                    ++n;
                }
            sum += s / n;
        }
    return sum;
}

}  // namespace

TEST(RollerFriction, ASlideCoastsToRestInTheDistanceItsRollersLoadGives) {
    // A vertical slide with gravity across it (along -x): the rollers, 1 m apart with the
    // body's centre of mass midway, carry m g between them, so the friction decelerates the
    // slide at mu g: from v0 it stops after v0^2 / (2 mu g) and dissipates m v0^2 / 2.
    const double m = 500, g = 9.81, mu = 0.1, v0 = 0.5;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity(forces, matter, Vec3(-g, 0, 0));
    // The slider moves along its frames' x axes: the frames turn x onto the vertical z.
    const Transform axisUp(Rotation(-Pi / 2, YAxis), Vec3(0));
    MobilizedBody::Slider slide(matter.Ground(), axisUp,
                                Body::Rigid(SimTK::MassProperties(m, Vec3(0, 0, 0.5), UnitInertia(1))), axisUp);
    const std::array<GuideRollerSpec, 2> rollers{GuideRollerSpec{0.0, true}, GuideRollerSpec{1.0, true}};
    RollerFrictionSpec law;
    law.coefficient = mu;
    auto* friction = new RollerFriction(forces, slide, 0.0, rollers, law);
    Force::Custom(forces, friction);
    system.realizeTopology();
    State s = system.getDefaultState();
    slide.setOneU(s, MobilizerUIndex(0), v0);
    // N starts at zero and reaches m g within a few lags (2 ms): 1 mm of the travel.
    RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-9);
    TimeStepper stepper(system, integ);
    stepper.initialize(s);
    stepper.stepTo(1.0);  // stops after v0 / (mu g) = 0.51 s
    const State& after = integ.getState();
    system.realize(after, Stage::Velocity);
    const double travel = slide.getOneQ(after, MobilizerQIndex(0));
    const double hand = v0 * v0 / (2 * mu * g);
    EXPECT_NEAR(travel, hand, 0.01 * hand);
    EXPECT_NEAR(friction->read(after).normal_N, m * g, 1e-3 * m * g);
    EXPECT_NEAR(friction->read(after).dissipated_J, 0.5 * m * v0 * v0, 0.01 * 0.5 * m * v0 * v0);
    EXPECT_LT(std::abs(slide.getOneU(after, MobilizerUIndex(0))), 0.01 * v0);
}

TEST(RollerFriction, LiftingSteadilyTheCylindersPushTheSlidesFrictionToo) {
    // The stage: n A p = W_s + 2 T + F_s - F_c, the chains holding T = W_c + F_c (the
    // carriage's rollers run on the stage, so its friction pushes the stage up as much as it
    // holds the carriage back): the friction raises the lifting pressure by
    // (F_s + F_c) / (n A), F = mu N with the rollers' loads N of the run without friction.
    const TestDefinition test = readTestDefinition(kData + "/tests/traigo80-lift-cycle-2t");
    nlohmann::json doc = readJsonFile(kVehicle);
    doc["mast"]["lift"].erase("roller_friction");
    const VehicleSpec frictionless = readVehicleSpecText(doc.dump(), kVehicle);
    const double mu = 0.05;
    doc["mast"]["lift"]["roller_friction"] = {{"coefficient", mu}};
    const VehicleSpec rubbing = readVehicleSpecText(doc.dump(), kVehicle);
    const LiftCycleOutcome without = simulateLiftCycle(frictionless, test);
    const LiftCycleOutcome with = simulateLiftCycle(rubbing, test);
    const double from = 2.0, to = 4.0;  // the valve fully open since 1 s, lifting at constant speed
    const TimeHistory& h0 = without.run.loads;
    const double n = static_cast<double>(frictionless.mast.lift.cylinders.size());
    const double A = frictionless.mast.lift.cylinder.piston_area_m2;
    const double hand = mu * (rollerLoadSum(h0, "stage", from, to) + rollerLoadSum(h0, "carriage", from, to)) / (n * A);
    const double rise = meanOver(with.run.loads, "lift_L_p", from, to) - meanOver(h0, "lift_L_p", from, to);
    EXPECT_NEAR(rise, hand, 0.03 * hand);
    EXPECT_GT(hand, 0.05 * with.features.staticPressureHand_Pa) << "a test that can tell";
    // Lowering, the friction holds the load up: the pressure falls below the frictionless one.
    EXPECT_LT(meanOver(with.run.loads, "lift_L_p", 6.3, 6.7), meanOver(h0, "lift_L_p", 6.3, 6.7));
    // At rest before the valve opens the column alone holds the load: the same static pressure.
    EXPECT_NEAR(with.features.startPressure_Pa, without.features.startPressure_Pa, 1e-6 * without.features.startPressure_Pa);
    EXPECT_GT(with.run.loads.get("lift_friction_dissipated_J").values.back(), 0.0);
}

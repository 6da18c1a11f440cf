// The rolling start (bench/rolling_start.h) claims that the static equilibrium carried
// forward at the test speed is the truck's steady straight-line rolling state. Checked from
// the equations of motion, not from a run: at that state every acceleration must vanish
// (what equilibrium means) and the tyres must neither slip nor push fore-aft, whatever the
// drive, so the run after it has nothing to settle.
#include "bench/forklift_model.h"
#include "bench/rolling_start.h"
#include "bench/static_equilibrium.h"
#include "bench/vehicle_spec.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;
using namespace SimTK;

namespace {

const std::string kTraigo = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
const std::string kMevea = std::string(FORKBENCH_DATA_DIR) + "/vehicles/mevea-2t/vehicle.json";
constexpr double kSpeed_mps = 11.0 / 3.6;

/// The rolling state of `spec` at the test speed, realized to Acceleration.
State rollingState(const ForkliftModel& model) {
    State s = calcStaticEquilibrium(model).state;
    model.system().realize(s, Stage::Velocity);
    const double radius = model.calcRollingRadius(s);
    model.setDriveTarget(s, kSpeed_mps, radius);
    setRollingStart(model, s, kSpeed_mps, radius, model.spec().drive.ramp_s);
    model.system().realize(s, Stage::Acceleration);
    return s;
}

void expectSteadyRolling(const VehicleSpec& spec) {
    const ForkliftModel model(spec, ObstacleDefinition{});
    const State s = rollingState(model);
    const double g = spec.gravity_mps2;
    // Every body moves forward at the speed (the wheels' centres included) ...
    for (MobilizedBodyIndex b(1); b < model.matter().getNumBodies(); ++b) {
        const MobilizedBody& body = model.matter().getMobilizedBody(b);
        const Vec3 v = body.getBodyOriginVelocity(s);
        EXPECT_NEAR(v[0], kSpeed_mps, 1e-9) << "body " << int(b);
        EXPECT_NEAR(v[1], 0.0, 1e-9) << "body " << int(b);
        EXPECT_NEAR(v[2], 0.0, 1e-9) << "body " << int(b);
        // ... without accelerating: the static equilibrium's own residual, far below
        // anything a sensor would see (a thousandth of g, a thousandth of a rad/s^2).
        const SpatialVec a = body.getBodyAcceleration(s);
        EXPECT_LT(a[1].norm(), 1e-3 * g) << "body " << int(b);
        EXPECT_LT(a[0].norm(), 1e-3) << "body " << int(b);
    }
    // The tyres roll without slip: no fore-aft force beyond a thousandth of the load.
    for (const TyreContactSample& c : model.contacts().calcContacts(s)) {
        EXPECT_GT(c.ground.normalForce_N, 0.0);
        EXPECT_LT(std::abs(c.ground.tangentialForce_N), 1e-3 * c.ground.normalForce_N);
    }
    EXPECT_DOUBLE_EQ(s.getTime(), spec.drive.ramp_s);
}

}  // namespace

TEST(RollingStart, IsASteadyStateWithTheSpeedController) {
    const VehicleSpec spec = readVehicleSpec(kTraigo);
    ASSERT_EQ(spec.drive.control, DriveControl::SpeedController);
    expectSteadyRolling(spec);
}

TEST(RollingStart, IsASteadyStateWithAHeldWheelAngle) {
    VehicleSpec spec = readVehicleSpec(kTraigo);
    spec.drive.torsional_stiffness_N_m_per_rad = 1e6;
    expectSteadyRolling(spec);
}

TEST(RollingStart, IsASteadyStateWithAPrescribedSpin) {
    VehicleSpec spec = readVehicleSpec(kTraigo);
    spec.drive.control = DriveControl::PrescribedSpin;
    expectSteadyRolling(spec);
}

TEST(RollingStart, IsASteadyStateOnTheOtherVehicle) { expectSteadyRolling(readVehicleSpec(kMevea)); }

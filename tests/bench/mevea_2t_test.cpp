// The second vehicle, from data only: the 3-wheel 2.0 t truck (data/vehicles/mevea-2t),
// one rear wheel station, TMeasy front tyres. Its tyres carry its weight at rest with the
// split its mass distribution implies, and it has a bounce and a pitch mode.
#include "bench/forklift_model.h"
#include "bench/mass_properties.h"
#include "bench/modal_analysis.h"
#include "bench/static_equilibrium.h"

#include <gtest/gtest.h>

using namespace forkbench;

namespace {
const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/mevea-2t/vehicle.json";
}

TEST(Mevea2t, ThreeWheelsCarryTheStatedWeightAtRest) {
    const VehicleSpec spec = readVehicleSpec(kVehicle);
    ASSERT_EQ(spec.stations.size(), 3u);
    EXPECT_NEAR(spec.totalMass_kg(), 3500.0, 1e-6);  // stated empty mass (printed masses corrected)
    EXPECT_NEAR(spec.wheelbase_m(), 1.40, 1e-9);
    for (const auto& b : spec.bodies) EXPECT_EQ(checkInertiaPhysical(b.mass.inertia_kgm2), "") << b.name;
    EXPECT_EQ(spec.contacts.at("front").ground.normal_law, NormalLaw::Tmeasy);
    const ForkliftModel model(spec, ObstacleDefinition{});
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    const auto contacts = model.contacts().calcContacts(eq.state);
    double front = 0, rear = 0;
    for (const auto& st : model.stations())
        for (int i : st.tyreIndices) (st.spec->axle == "front" ? front : rear) += contacts[i].ground.normalForce_N;
    const double g = spec.gravity_mps2;
    EXPECT_NEAR(front + rear, 3500.0 * g, 1e-6 * 3500.0 * g);
    // Axle split from the COM over the wheelbase (static balance on three points).
    double mx = 0;
    for (const auto& b : spec.bodies) mx += b.mass.mass_kg * b.mass.com_m[0];
    const double rearShare = -(mx / 3500.0) / 1.40;
    EXPECT_NEAR(rear / (front + rear), rearShare, 0.01);
}

TEST(Mevea2t, HasBounceAndPitchModesBelow30Hz) {
    const ForkliftModel model(readVehicleSpec(kVehicle), ObstacleDefinition{});
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    const std::vector<Mode> modes = calcModes(linearise(model, eq.state));
    ASSERT_FALSE(modes.empty());
    int bounce = 0, pitch = 0;
    for (const auto& m : modes) {
        EXPECT_LT(m.frequency_hz, 30.0);
        EXPECT_GT(m.frequency_hz, 0.0);
        bounce += m.label == "bounce";
        pitch += m.label == "pitch";
    }
    EXPECT_EQ(bounce, 1);
    EXPECT_EQ(pitch, 1);
}

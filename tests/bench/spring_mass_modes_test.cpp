// A one-body spring–mass on a bushing: the linearised frequency from the finite-
// differenced state derivative equals sqrt(k/m) / 2 pi.
#include "bench/forklift_model.h"
#include "bench/modal_analysis.h"
#include "bench/static_equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

TEST(SpringMassModes, BushingOscillatorFrequency) {
    VehicleSpec spec;
    spec.name = "spring-mass";
    spec.file = "in-memory";
    BodySpec block;
    block.name = "block";
    block.mass.mass_kg = 250.0;
    block.mass.com_m = {0, 0, 1};
    block.mass.inertia_kgm2 = {{{10, 0, 0}, {0, 10, 0}, {0, 0, 10}}};
    spec.bodies.push_back(block);
    JointSpec slide;
    slide.name = "slide";
    slide.type = JointType::Translation;
    slide.parent = "ground";
    slide.child = "block";
    slide.location_m = {0, 0, 1};
    spec.joints.push_back(slide);
    BushingSpec spring;
    spring.name = "spring";
    spring.parent = "ground";
    spring.child = "block";
    spring.location_m = {0, 0, 1};
    const double kz = 4.0e5, kx = 1.0e5;
    spring.law.stiffness_translation_N_per_m = {kx, kx, kz};
    spring.law.damping_translation_N_s_per_m = {0, 0, 100.0};
    spec.bushings.push_back(spring);

    const ForkliftModel model(spec, ObstacleDefinition{});
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    const std::vector<Mode> modes = calcModes(linearise(model, eq.state));
    ASSERT_EQ(modes.size(), 3u);  // x and y at sqrt(kx/m), z at sqrt(kz/m)
    const double m = 250.0;
    EXPECT_NEAR(modes[0].undamped_hz, std::sqrt(kx / m) / (2 * M_PI), 1e-3 * modes[0].undamped_hz);
    EXPECT_NEAR(modes[2].undamped_hz, std::sqrt(kz / m) / (2 * M_PI), 1e-3 * modes[2].undamped_hz);
    // zeta = c / (2 sqrt(k m))
    EXPECT_NEAR(modes[2].damping_ratio, 100.0 / (2 * std::sqrt(kz * m)), 1e-4);
}

// The absorbing rule and the checks' pass/fail from hand-set values: a parameter that
// carries an extension's effect counts as absorbing within 2 % of its optimiser range of the
// bound opposite its neutral value, measured in ln x for log-scaled ones.
#include "diagnosis/diagnosis_physics_checks.h"
#include "calibration/parameter_map.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {
const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

struct Fixture {
    VehicleSpec vehicle = readVehicleSpec(kVehicle);
    CalibrationSpec empty;
    ParameterMap map{empty, vehicle};
};

std::vector<double> withValue(const CandidateModel& m, const std::string& key, double v) {
    std::vector<double> x = m.initialPhysical();
    for (std::size_t i = 0; i < x.size(); ++i)
        if (m.parameters()[i].key == key) x[i] = v;
    return x;
}
}  // namespace

TEST(PhysicsChecks, SoftBendingStiffnessIsAbsorbing) {
    Fixture f;
    const CandidateModel flex(f.vehicle, f.map, {}, "chassis_flex");
    const std::vector<std::string> effect = {"bending_stiffness_N_m_per_rad"};
    // Neutral 1e10 (its upper bound); the range 1e6..1e10 is ln(1e4) = 9.21 wide in ln k:
    // 1.1e6 is ln(1.1) / 9.21 = 1.0 % from the soft end, 2e6 is 7.5 %.
    const auto at11 = findAbsorbing(flex, withValue(flex, "bending_stiffness_N_m_per_rad", 1.1e6), effect);
    ASSERT_EQ(at11.size(), 1u);
    EXPECT_NEAR(at11[0].distanceFraction, std::log(1.1) / std::log(1e4), 1e-9);
    EXPECT_DOUBLE_EQ(at11[0].bound, 1e6);
    EXPECT_TRUE(findAbsorbing(flex, withValue(flex, "bending_stiffness_N_m_per_rad", 2e6), effect).empty());
    // The damping at its bound does not carry the effect: not listed, not absorbing.
    EXPECT_TRUE(findAbsorbing(flex, withValue(flex, "bending_damping_N_m_s_per_rad", 1e2), effect).empty());
}

TEST(PhysicsChecks, WidestPlayIsAbsorbingNeutralPlayIsNot) {
    Fixture f;
    const CandidateModel play(f.vehicle, f.map, {}, "rear_backlash");
    const std::vector<std::string> effect = {"gap_m"};
    // Neutral 0 m, range 0..10 mm, linear: 9.9 mm is 1 % from the widest, 9.7 mm 3 %.
    EXPECT_EQ(findAbsorbing(play, withValue(play, "gap_m", 0.0099), effect).size(), 1u);
    EXPECT_TRUE(findAbsorbing(play, withValue(play, "gap_m", 0.0097), effect).empty());
    EXPECT_TRUE(findAbsorbing(play, withValue(play, "gap_m", 0.0), effect).empty());
}

TEST(PhysicsChecks, PassNeedsSignatureNoAbsorbingAndTheControlBeaten) {
    PhysicsChecks c;
    EXPECT_FALSE(c.pass());  // a signature never evaluated does not pass
    c.signature = {true, 2.0, 1.5, 25.0};
    EXPECT_TRUE(c.pass());   // no control could be built: the other checks decide
    c.control = {true, "control_2", 1.2, false};
    EXPECT_FALSE(c.pass());
    EXPECT_EQ(c.reasons().size(), 1u);
    c.control.beaten = true;
    EXPECT_TRUE(c.pass());
    c.signature.candidateRms = 2.1;  // rose
    EXPECT_FALSE(c.pass());
    c.signature.candidateRms = 1.5;
    c.absorbing.push_back({"rear_backlash.gap_m", 0.0099, 0.0, 0.01, 0.01});
    EXPECT_FALSE(c.pass());
    EXPECT_EQ(c.reasons().size(), 1u);
}

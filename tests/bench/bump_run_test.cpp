// The full bump run of the bundled test: the pattern the study describes, checked
// against the test's own geometry and timing (not against the program's output).
#include "measurement/simulation.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

const SimulationOutcome& outcome() {
    static const SimulationOutcome o = [] {
        const VehicleSpec v = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
        const TestDefinition t = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
        return simulateBumpTest(v, t);
    }();
    return o;
}
}  // namespace

TEST(BumpRun, ChannelsShareTheRecordTimeBase) {
    const TestDefinition t = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    const TimeHistory& ch = outcome().run.channels;
    EXPECT_EQ(ch.sampleCount(), static_cast<std::size_t>(std::lround(t.record_length_s * t.sample_rate_hz)));
    EXPECT_DOUBLE_EQ(ch.time_s.front(), 0.0);
    EXPECT_NEAR(ch.sampleStep(), 1.0 / t.sample_rate_hz, 1e-12);
    for (const char* name : {"FL_ax", "FL_az", "FR_az", "RL_az", "RR_az", "CH_az", "SE_az"}) {
        ASSERT_NE(ch.find(name), nullptr) << name;
        for (double v : ch.get(name).values) ASSERT_TRUE(std::isfinite(v)) << name;
    }
    // Before the obstacle the truck rolls steadily: the hubs read about zero.
    const auto& fl = ch.get("FL_az").values;
    for (std::size_t k = 0; k < static_cast<std::size_t>(0.5 * t.sample_rate_hz); ++k) EXPECT_LT(std::abs(fl[k]), 1.0);
}

TEST(BumpRun, FrontLiftsOffAndLandsAfterTheImpact) {
    const SimulationOutcome& o = outcome();
    const VehicleSpec v = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    // The front contact is where the record puts it.
    EXPECT_NEAR(o.run.frontContact_s - o.run.recordStart_s, 0.75, 1e-9);
    bool frontLifted = false;
    for (const auto& station : v.stations) {
        if (station.axle != "front") continue;
        const auto intervals = findLiftoffIntervals(o.run.loads, station);
        for (const auto& [a, b] : intervals)
            if (a > o.windows.frontImpact_s && a < o.windows.rearImpact_s && b > a) frontLifted = true;
    }
    EXPECT_TRUE(frontLifted);
    EXPECT_GE(o.pk1.time_s, o.windows.frontImpact_s);
    EXPECT_LT(o.pk1.time_s, o.windows.rearImpact_s);
    EXPECT_GT(o.pk1.value_mps2, 9.81);  // a rebound of more than 1 g
}

TEST(BumpRun, RearImpactFollowsByWheelbaseOverSpeed) {
    const SimulationOutcome& o = outcome();
    const TestDefinition t = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    EXPECT_NEAR(o.windows.rearImpact_s - o.windows.frontImpact_s, 2.3 / t.speed_mps(), 1e-9);
    // The rear tyres meet the obstacle within a few centimetres of travel of t_r.
    const TimeHistory& loads = o.run.loads;
    double firstRear = -1;
    for (std::size_t k = 0; k < loads.sampleCount() && firstRear < 0; ++k)
        if (loads.get("tyre_RL_obstacle_Fn").values[k] > 0) firstRear = loads.time_s[k];
    EXPECT_NEAR(firstRear, o.windows.rearImpact_s, 0.05);
    EXPECT_GE(o.pk2.time_s, o.windows.rearImpact_s + 0.2);
    EXPECT_LE(o.pk2.time_s, o.windows.rearImpact_s + 0.8);
}

TEST(BumpRun, HubForceRisesSeveralTimesAboveStatic) {
    const SimulationOutcome& o = outcome();
    const auto& hub = o.run.loads.get("hub_FL_Fmag").values;
    const double stat = o.run.statics.front().hubForce_N;
    double peak = 0;
    for (double f : hub) peak = std::max(peak, f);
    EXPECT_NEAR(hub.front(), stat, 0.05 * stat);  // rolling steadily before the obstacle
    EXPECT_GT(peak, 2.0 * stat);
}

TEST(BumpRun, StepBudgetFailsTheRunWithTimeAndCount) {
    const VehicleSpec v = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    const TestDefinition t = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    // The full run takes thousands of steps (max step 2 ms over more than 5 s): 200 ends it
    // in the run-up, long before the record.
    SimulationOptions options;
    options.computeModes = false;
    options.bump.maxSteps = 200;
    try {
        simulateBumpTest(v, t, options);
        FAIL() << "expected ComputationError";
    } catch (const ComputationError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("step budget exhausted at t = "), std::string::npos) << m;
        EXPECT_NE(m.find("the budget is 200"), std::string::npos) << m;
    }
    EXPECT_GT(outcome().run.steps, 2500);  // 5 s at <= 2 ms per step
}

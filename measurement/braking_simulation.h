#pragma once
/// One simulated braking test, as `simulate` runs it: the braking run on the vehicle with
/// the test's payload, and the figures a brake test reports.
#include "bench/braking_test.h"
#include "bench/vehicle_spec.h"

#include <map>
#include <string>

namespace forkbench {

/// Figures of a braking record, from the truck's motion and the hub loads.
struct BrakingFeatures {
    double speedAtBrake_mps = 0;       ///< v_0, at record time braking.start_s
    /// Record time when the speed first falls to 1 % of v_0; NaN when it never does.
    double stopTime_s = 0;
    /// Distance from the brake application to the stop (to the record's end without one).
    double stoppingDistance_m = 0;
    /// Mean fully developed deceleration (UN ECE R13): (v_b^2 - v_e^2) / (2 (s_e - s_b))
    /// between v_b = 0.8 v_0 and v_e = 0.1 v_0; NaN when the speed never falls to v_e.
    double meanDeceleration_mps2 = 0;
    double peakDeceleration_mps2 = 0;  ///< largest -dv/dt after the application
    /// Per station: the largest |Fx| and Fz of its hub interface after the application.
    std::map<std::string, double> peakHubFx_N, peakHubFz_N;
};

struct BrakingOutcome {
    BrakingTestResult run;
    BrakingFeatures features;
    double wallTime_s = 0;
};

BrakingFeatures calcBrakingFeatures(const BrakingTestResult& run, const TestDefinition& test,
                                    const VehicleSpec& vehicle);

/// @throws InputError (no brakes, a bump test, a bad payload) or ComputationError.
BrakingOutcome simulateBrakingTest(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const BrakingTestOptions& options = {});

}  // namespace forkbench

#pragma once
/// One simulated lift cycle, as `simulate` runs it: the vehicle with the test's payload and
/// its lift running on the test's valve command, and the figures a lift test reports.
#include "bench/lift_cycle_test.h"
#include "bench/vehicle_spec.h"

#include <map>
#include <string>

namespace forkbench {

struct LiftCycleFeatures {
    /// The carriage's lift above its design position: at the record's start and end, and
    /// its highest [m].
    double startLift_m = 0, endLift_m = 0, maxLift_m = 0;
    /// The carriage's fastest rise and fall over the record [m/s] (central differences of
    /// the lift at the samples; the fall as a positive speed).
    double maxLiftSpeed_mps = 0, maxLoweringSpeed_mps = 0;
    /// The carriage's rise over the driven stage's (the one the cylinders push) between the
    /// record's lowest and highest positions of that stage: the chain ratio (2 for a duplex
    /// lift, 3 for a triplex: designChainRatio); NaN when the stage does not move.
    double chainRatio = 0, designChainRatio = 2;
    /// Static lift pressure by hand (mast_lift_spec.h) and the model's at the record's start.
    double staticPressureHand_Pa = 0, startPressure_Pa = 0;
    double peakPressure_Pa = 0;                  ///< over every lift cylinder
    double minChainTension_N = 0, maxChainTension_N = 0;
    double peakStopForce_N = 0;                  ///< |F| of any slide's end stops
    double stopsAbsorbed_J = 0;                  ///< at the record's end
    std::map<std::string, double> peakHubFz_N;   ///< per station
};

struct LiftCycleOutcome {
    LiftCycleResult run;
    LiftCycleFeatures features;
    double wallTime_s = 0;
};

LiftCycleFeatures calcLiftCycleFeatures(const LiftCycleResult& run, const VehicleSpec& liftingVehicle);

/// @throws InputError (no lift, not a lift cycle, a bad payload) or ComputationError.
LiftCycleOutcome simulateLiftCycle(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const LiftCycleOptions& options = {});

}  // namespace forkbench

#pragma once
/// Straight-line braking on flat ground: static equilibrium, the truck brought to the test
/// speed (bench/run_start.h) and the record from ramp_s + settle_s on. At record time
/// `braking.start_s` the drive's torque ends and the service brakes (the vehicle's
/// "brakes") rise to the demanded torque; the tyres' longitudinal law carries the braking
/// force, locking or not. Channels are conditioned as the rig's; the truck's motion (its
/// centre of mass along the road) is recorded beside them.
#include "bench/forklift_model.h"
#include "bench/run_start.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct BrakingTestOptions {
    /// Extra samples before and after the record for the zero-phase low-pass [s].
    double padding_s = 0.1;
    int lowpassOrder = 4;
    /// Integrator steps the whole run may take (0: no limit), as in BumpTestOptions.
    long maxSteps = 0;
    std::function<void(const std::string&)> progress;
};

struct BrakingTestResult {
    TimeHistory channels;             ///< rig layout, record window, time from 0
    TimeHistory loads;                ///< interface and contact loads, same window
    /// The centre of mass of the whole truck along the road, same window: speed_mps,
    /// distance_m (from record time 0) and deceleration_mps2 (-dv/dt, from the
    /// accelerations, not differentiated).
    TimeHistory motion;
    std::vector<StationStatics> statics;
    SimTK::State equilibrium;
    double rollingRadius_m = 0;
    double recordStart_s = 0;         ///< simulation time of record time 0
    double simulatedTime_s = 0;       ///< span integrated
    long steps = 0;
};

/// @throws InputError when the vehicle has no brakes, prescribes its wheel spin or settles
/// for less than the padding; ComputationError when the integration fails or diverges.
BrakingTestResult runBrakingTest(const ForkliftModel& model, const TestDefinition& test,
                                 const BrakingTestOptions& options = {});

}  // namespace forkbench

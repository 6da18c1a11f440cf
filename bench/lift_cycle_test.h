#pragma once
/// A lift cycle: the truck standing on flat ground (the drive holding zero speed) while the
/// mast's lift follows the test's valve command. Static equilibrium with the carriage at the
/// start height (the closed valve holding it), the truck settled as every run starts
/// (bench/run_start.h, at zero speed), and the record from ramp_s + settle_s on: the rig's
/// channels and loads.csv, the lift's channels included (lift_loads.h).
#include "bench/forklift_model.h"
#include "bench/run_start.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct LiftCycleOptions {
    double padding_s = 0.1;     ///< extra samples for the zero-phase low-pass, as the other runs
    int lowpassOrder = 4;
    long maxSteps = 0;          ///< integrator steps the run may take (0: no limit)
    std::function<void(const std::string&)> progress;
};

struct LiftCycleResult {
    TimeHistory channels;             ///< rig layout, record window, time from 0
    TimeHistory loads;                ///< interface, contact and lift loads, same window
    std::vector<StationStatics> statics;
    SimTK::State equilibrium;
    double recordStart_s = 0;         ///< simulation time of record time 0
    double simulatedTime_s = 0;
    long steps = 0;
};

/// The simulation time of record time 0 for `spec`: the valve command is shifted by it
/// (withTestLift) before the model is built.
double calcLiftCycleRecordStart_s(const VehicleSpec& spec);

/// `model` must be built from withTestLift's spec. @throws InputError when its lift does not
/// run or the vehicle settles for less than the padding; ComputationError when the
/// integration fails or diverges.
LiftCycleResult runLiftCycleTest(const ForkliftModel& model, const TestDefinition& test,
                                 const LiftCycleOptions& options = {});

}  // namespace forkbench

#pragma once
/// The start every dynamic run shares (the bump test, the braking test): the static
/// equilibrium and its loads, then the truck brought to the test speed, from rest along
/// the run-up law or by the rolling start (the vehicle file's drive.start), and held there
/// up to the time the test's own part begins.
#include "bench/forklift_model.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace forkbench {

struct StationStatics {
    std::string station;
    double hubForce_N = 0;            ///< |F| of the hub interface at rest
    double tyreLoad_N = 0;            ///< sum of the station's tyre normal forces at rest
};

struct RunStart {
    SimTK::State equilibrium;         ///< the static equilibrium, realized to Acceleration
    std::vector<StationStatics> statics;
    double rollingRadius_m = 0;       ///< loaded radius of the driven tyres at rest
    double start_s = 0;               ///< where integration began: 0 from rest, ramp_s rolling
    std::unique_ptr<SimTK::Integrator> integrator;
    std::unique_ptr<SimTK::TimeStepper> stepper;  ///< at `until_s`
};

/// A record that starts `padding_s` before its time 0 needs the truck to settle at least that
/// long (drive.settle_s). @throws InputError naming the field, `record` saying which record.
void requireSettleCoversPadding(const VehicleSpec& spec, double padding_s, const std::string& record);

/// Equilibrium, statics and the run at `speed_mps` up to simulation time `until_s`
/// (>= the ramp's end). @throws ComputationError (equilibrium, integration) or InputError
/// (no driven station).
RunStart startRunAtSpeed(const ForkliftModel& model, double speed_mps, double until_s, long maxSteps,
                         const std::function<void(const std::string&)>& say);

}  // namespace forkbench

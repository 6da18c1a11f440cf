#pragma once
/// What every dynamic run of the truck shares (the bump test, the braking test): the
/// integrator the vehicle file chooses, stepping with a clear error when the integration
/// fails, stops or exhausts its step budget, the divergence check at each sample, and the
/// record window cut from the padded record.
#include "bench/forklift_model.h"
#include "loads/time_history.h"

#include <memory>

namespace forkbench {

/// The integrator of `solver` on `system`: accuracy, maximum step, interpolated reports.
std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::MultibodySystem& system, const SolverSpec& solver);

/// Steps to `t`, or throws ComputationError with the simulated time and the integrator's
/// reason, or when the run has taken more than `maxSteps` integrator steps (0: no limit).
void advanceTo(SimTK::TimeStepper& stepper, SimTK::Integrator& integ, double t, long maxSteps);

/// Diverged states are caught at every sample: NaN/inf anywhere, or a tyre pushed deeper
/// into a surface than a third of its radius (no solid tyre survives that).
/// @throws ComputationError saying when and what.
void checkSane(const ForkliftModel& model, const SimTK::State& s, const std::vector<TyreContactSample>& contacts);

/// `count` samples of `full` from sample `first` on, the time column restarting at 0.
TimeHistory window(const TimeHistory& full, std::size_t first, std::size_t count, double fs);

}  // namespace forkbench

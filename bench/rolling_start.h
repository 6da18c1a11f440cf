#pragma once
/// The rolling start: the run-up's end state taken without simulating the run-up. On flat
/// ground at constant speed the truck rolls in its static equilibrium, carried forward:
/// the tyre laws have no rolling resistance, the drive's feed-forward torque is zero at
/// constant speed and its feedback has no speed error, so equilibrium plus a rigid
/// forward motion (and each wheel's spin rate) is the steady state itself, not a guess
/// of it. Only the run-up's own transients are missing, which `settle_s` lets decay in the
/// run from rest anyway.
#include "bench/forklift_model.h"

namespace forkbench {

/// Puts the static equilibrium `state` into steady rolling at
/// `speed_mps` at time `time_s`, the end of the run-up ramp: the root body moves forward at
/// the speed; a driven wheel spins at speed / `rollingRadius_m` (the drive's own
/// reference, so its speed loop starts without error), any other wheel at speed over its
/// tyres' loaded radius; a wheel whose angle the drive holds sits on the hold's reference
/// angle. Every other joint keeps its equilibrium pose and no relative velocity.
void setRollingStart(const ForkliftModel& model, SimTK::State& state, double speed_mps, double rollingRadius_m,
                     double time_s);

}  // namespace forkbench

#pragma once
/// States at the record's sample times without asking the integrator for them.
///
/// Asked for a report time, Simbody 3.7's CPodes integrator realizes the state it returns
/// and, at the next call, realizes that same state again before it steps on (it resets the
/// time, which invalidates every stage). At 2 kHz with steps of about 2 ms that is two full
/// realizations per sample, one of them wasted, plus CPodes' own interpolation. Here the
/// integrator returns at each of its internal steps instead; a sample inside the last step
/// is the cubic Hermite interpolant of the state between the step's ends (their values and
/// derivatives, both at hand), realized once in a scratch state. Cubic Hermite is exact to
/// third order in the step, as the integrator's own error control is (BDF order up to 5
/// on smooth stretches, low order through the impacts, where the steps are short).
#include "bench/simbody.h"

namespace forkbench {

class StepInterpolation {
public:
    /// `horizon_s`: the last time that will be asked for (the integrator never steps
    /// beyond it). From the first call on, the integrator returns at each internal step
    /// and the stepper reports each of them.
    StepInterpolation(const SimTK::System& system, double horizon_s);

    /// The state at `t` (not before the previous call's), realized through
    /// Stage::Acceleration; valid until the next call.
    /// @throws ComputationError as advanceTo does.
    const SimTK::State& stateAt(SimTK::TimeStepper& stepper, SimTK::Integrator& integ, double t, long maxSteps);

private:
    void takeStepEnd(const SimTK::State& s);

    const SimTK::System& system_;
    const double horizon_s_;
    bool started_ = false;
    bool stepped_ = false;  ///< the integrator has stepped since the first call
    SimTK::State scratch_;  ///< the integrator's state once (discrete variables), then interpolants
    double tA_ = 0, tB_ = 0;
    SimTK::Vector yA_, ydotA_, yB_, ydotB_;
};

}  // namespace forkbench

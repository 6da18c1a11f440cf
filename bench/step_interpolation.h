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
    /// Steps `integ` (just initialized through `stepper`) on from its state; `horizon_s`:
    /// the last time that will be asked for (the integrator never steps beyond it);
    /// `maxSteps` as advanceTo's. From here on the integrator returns at each internal step
    /// and the stepper reports each of them.
    StepInterpolation(const SimTK::System& system, SimTK::TimeStepper& stepper, SimTK::Integrator& integ,
                      double horizon_s, long maxSteps);

    /// The state at `t`, realized through Stage::Acceleration; valid until the next call.
    /// @throws ComputationError as advanceTo does; std::logic_error for a `t` beyond the
    /// horizon or before the last step's start.
    const SimTK::State& stateAt(double t);

private:
    void takeStepEnd(const SimTK::State& s);

    const SimTK::System& system_;
    SimTK::TimeStepper& stepper_;
    SimTK::Integrator& integ_;
    const double horizon_s_;
    const long maxSteps_;
    bool stepped_ = false;  ///< the integrator has stepped since construction
    SimTK::State scratch_;  ///< the integrator's state once (discrete variables), then interpolants
    double tA_ = 0, tB_ = 0;
    SimTK::Vector yA_, ydotA_, yB_, ydotB_;
};

}  // namespace forkbench

#include "bench/step_interpolation.h"

#include "bench/run_integration.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace forkbench {

using namespace SimTK;

StepInterpolation::StepInterpolation(const System& system, TimeStepper& stepper, Integrator& integ, double horizon_s,
                                     long maxSteps)
    : system_(system), stepper_(stepper), integ_(integ), horizon_s_(horizon_s), maxSteps_(maxSteps) {
    integ_.setReturnEveryInternalStep(true);
    stepper_.setReportAllSignificantStates(true);
    scratch_ = integ_.getState();  // the one copy: the discrete variables stay as they are
    takeStepEnd(integ_.getState());
    tA_ = tB_;
}

void StepInterpolation::takeStepEnd(const State& s) {
    system_.realize(s, Stage::Acceleration);  // a no-op for the integrator's returned states
    std::swap(yA_, yB_);
    std::swap(ydotA_, ydotB_);
    tA_ = tB_;
    tB_ = s.getTime();
    yB_ = s.getY();
    ydotB_ = s.getYDot();
}

const State& StepInterpolation::stateAt(double t) {
    const double tol = 1e-12 * std::max(1.0, std::abs(t));
    if (t > horizon_s_ + tol || t < tA_ - tol) {
        std::ostringstream msg;
        msg << "StepInterpolation: t = " << t << " s lies outside [" << tA_ << ", " << horizon_s_
            << "] s (the last step's start and the horizon)";
        throw std::logic_error(msg.str());
    }
    while (tB_ < t) {
        // CPodes sizes its first step after an initialize by the report time it is given:
        // the next sample, as when it reports every sample. Sized by the horizon instead, the
        // first step is far too long, and the path that follows shifts with the parameters
        // ten times as much (pk1 jitters by 0.1 % under 0.02 % parameter changes).
        advanceTo(stepper_, integ_, stepped_ ? horizon_s_ : t, maxSteps_);
        if (integ_.getTime() > tB_) {  // else: a start of interval, no time passed
            takeStepEnd(integ_.getState());
            stepped_ = true;
        }
    }
    // At a step end (within rounding): the integrator's state itself, already realized.
    if (std::abs(t - tB_) <= tol) return integ_.getState();

    const double h = tB_ - tA_, s = (t - tA_) / h, s2 = s * s, s3 = s2 * s;
    const double hA = 2 * s3 - 3 * s2 + 1, hdA = (s3 - 2 * s2 + s) * h, hB = 3 * s2 - 2 * s3, hdB = (s3 - s2) * h;
    scratch_.updTime() = t;
    Vector& y = scratch_.updY();
    for (int i = 0; i < y.size(); ++i) y[i] = hA * yA_[i] + hdA * ydotA_[i] + hB * yB_[i] + hdB * ydotB_[i];
    // As the integrator prepares its own interpolated states: prescribed motion (the
    // driven wheels) overrides the interpolated q and u where it applies.
    system_.realize(scratch_, Stage::Time);
    system_.prescribeQ(scratch_);
    system_.realize(scratch_, Stage::Position);
    system_.prescribeU(scratch_);
    system_.realize(scratch_, Stage::Acceleration);
    return scratch_;
}

}  // namespace forkbench

#pragma once
/// The rig's record of a dynamic run, shared by the bump, braking and lift-cycle tests: at
/// each sample the state there (step_interpolation.h) is checked for divergence, and the
/// sensor channels and interface loads are appended; at the end the channels get the rig's
/// zero-phase low-pass and both are cut to the record window inside the padding.
#include "bench/accelerometers.h"
#include "bench/forklift_model.h"
#include "bench/interface_loads.h"
#include "bench/step_interpolation.h"
#include "loads/time_history.h"

namespace forkbench {

class RecordSampler {
public:
    /// `atRest`: the equilibrium the accelerometers measure from; `samples`: padding
    /// included; `lastSample_s`: the time of the last one (the integrator stops there).
    /// The record steps `integ`, just initialized through `stepper`, with at most `maxSteps`
    /// integrator steps in the run (0: no limit).
    RecordSampler(const ForkliftModel& model, const SimTK::State& atRest, std::size_t samples, double lastSample_s,
                  SimTK::TimeStepper& stepper, SimTK::Integrator& integ, long maxSteps);

    /// Steps past `t` (later than the previous sample) and records the sample there.
    /// Returns the state, realized to Acceleration, valid until the next sample.
    /// @throws ComputationError when the integration fails or the state diverges.
    const SimTK::State& sampleAt(double t);

    /// The recorded time of the last sample [s].
    double lastTime() const { return rawChannels_.time_s.back(); }

    /// Channels low-passed zero-phase at `lowpass_hz` (single-pass order `order`), then both
    /// histories cut to `count` samples from sample `first` on, time from 0.
    void finish(std::size_t first, std::size_t count, double fs, double lowpass_hz, int order, TimeHistory& channels,
                TimeHistory& loads) const;

private:
    const ForkliftModel& model_;
    const Accelerometers sensors_;
    const InterfaceLoads loads_;
    StepInterpolation steps_;
    TimeHistory rawChannels_, rawLoads_;
};

}  // namespace forkbench

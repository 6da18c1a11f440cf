#include "bench/lift_cycle_test.h"

#include "bench/record_sampler.h"
#include "common/errors.h"

#include <cmath>

namespace forkbench {

using namespace SimTK;

double calcLiftCycleRecordStart_s(const VehicleSpec& spec) {
    return spec.drive.ramp_s + spec.drive.settle_s;
}

LiftCycleResult runLiftCycleTest(const ForkliftModel& model, const TestDefinition& test,
                                 const LiftCycleOptions& options) {
    auto say = [&](const std::string& m) { if (options.progress) options.progress(m); };
    requireTestKind(test, TestKind::LiftCycle, "the lift cycle");
    const VehicleSpec& spec = model.spec();
    if (!model.lift().runs)
        throw InputError(spec.file + ": mast.lift: the model's lift does not run (build it from withTestLift)");
    requireSettleCoversPadding(spec, options.padding_s, "a lift cycle's record");
    const double fs = test.sample_rate_hz, dt = 1.0 / fs;
    const double t0 = calcLiftCycleRecordStart_s(spec);
    const long pad = std::lround(options.padding_s * fs);
    const double firstSample = t0 - static_cast<double>(pad) * dt;

    RunStart start = startRunAtSpeed(model, 0.0, firstSample, options.maxSteps, say);
    LiftCycleResult result;
    result.equilibrium = start.equilibrium;
    result.statics = start.statics;
    result.recordStart_s = t0;
    Integrator& integ = *start.integrator;
    TimeStepper& stepper = *start.stepper;

    const std::size_t n = test.sampleCount();
    const long total = static_cast<long>(n) + 2 * pad;
    RecordSampler record(model, result.equilibrium, static_cast<std::size_t>(total),
                         firstSample + static_cast<double>(total - 1) * dt, stepper, integ, options.maxSteps);
    say("record (lift cycle, " + std::to_string(test.record_length_s).substr(0, 5) + " s)");
    for (long k = 0; k < total; ++k) {
        record.sampleAt(firstSample + static_cast<double>(k) * dt);
        if (k % static_cast<long>(fs) == 0) say("recorded " + std::to_string(static_cast<int>(100.0 * k / total)) + " %");
    }
    record.finish(static_cast<std::size_t>(pad), n, fs, test.lowpass_hz, options.lowpassOrder, result.channels,
                  result.loads);
    result.simulatedTime_s = record.lastTime() - start.start_s;
    result.steps = integ.getNumStepsTaken();
    return result;
}

}  // namespace forkbench

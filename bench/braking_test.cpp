#include "bench/braking_test.h"

#include "bench/record_sampler.h"
#include "bench/run_integration.h"
#include "common/errors.h"

#include <cmath>

namespace forkbench {

using namespace SimTK;

namespace {

void checkBrakingSetup(const ForkliftModel& model, const BrakingTestOptions& options) {
    const VehicleSpec& spec = model.spec();
    if (!model.brakes())
        throw InputError(spec.file + ": brakes: a braking test needs the vehicle's service brakes (a \"brakes\" section "
                                     "with the braked axle and its torque)");
    if (!model.driveTorque())
        throw InputError(spec.file + ": drive.control: a braking test needs \"speed_controller\" (a prescribed spin "
                                     "cannot be braked)");
    requireSettleCoversPadding(spec, options.padding_s, "a braking record");
}

}  // namespace

BrakingTestResult runBrakingTest(const ForkliftModel& model, const TestDefinition& test,
                                 const BrakingTestOptions& options) {
    auto say = [&](const std::string& m) { if (options.progress) options.progress(m); };
    checkBrakingSetup(model, options);
    const VehicleSpec& spec = model.spec();
    const double V = test.speed_mps(), fs = test.sample_rate_hz, dt = 1.0 / fs;
    const double t0 = spec.drive.ramp_s + spec.drive.settle_s;
    const long pad = std::lround(options.padding_s * fs);
    const double firstSample = t0 - static_cast<double>(pad) * dt;

    RunStart start = startRunAtSpeed(model, V, firstSample, options.maxSteps, say);
    BrakingTestResult result;
    result.equilibrium = start.equilibrium;
    result.statics = start.statics;
    result.rollingRadius_m = start.rollingRadius_m;
    result.recordStart_s = t0;
    Integrator& integ = *start.integrator;
    TimeStepper& stepper = *start.stepper;

    // The driver leaves the accelerator and brakes at once.
    State s = integ.getState();
    const double brakeOn = t0 + test.braking.start_s;
    model.driveTorque()->setRelease(s, brakeOn);
    model.brakes()->setApplication(s, brakeOn, test.braking.demand, test.braking.rise_time_s);
    model.system().realize(s, Stage::Position);
    stepper.initialize(s);

    const std::size_t n = test.sampleCount();
    const long total = static_cast<long>(n) + 2 * pad;
    RecordSampler record(model, result.equilibrium, static_cast<std::size_t>(total),
                         firstSample + static_cast<double>(total - 1) * dt, stepper, integ, options.maxSteps);
    Channel speed{"speed_mps", "m/s", {}}, distance{"distance_m", "m", {}}, deceleration{"deceleration_mps2", "m/s^2", {}};
    double x0 = 0;
    say("record (brakes on at " + std::to_string(test.braking.start_s).substr(0, 5) + " s)");
    for (long k = 0; k < total; ++k) {
        const double t = firstSample + static_cast<double>(k) * dt;
        const State& sample = record.sampleAt(t);
        if (k >= pad && k < pad + static_cast<long>(n)) {
            const SimbodyMatterSubsystem& matter = model.matter();
            const double x = matter.calcSystemMassCenterLocationInGround(sample)[0];
            if (k == pad) x0 = x;
            speed.values.push_back(matter.calcSystemMassCenterVelocityInGround(sample)[0]);
            distance.values.push_back(x - x0);
            deceleration.values.push_back(-matter.calcSystemMassCenterAccelerationInGround(sample)[0]);
        }
        if (k % static_cast<long>(fs / 2) == 0) say("recorded " + std::to_string(static_cast<int>(100.0 * k / total)) + " %");
    }
    record.finish(static_cast<std::size_t>(pad), n, fs, test.lowpass_hz, options.lowpassOrder, result.channels,
                  result.loads);
    result.motion.time_s = result.channels.time_s;
    result.motion.channels = {speed, distance, deceleration};
    result.simulatedTime_s = record.lastTime() - start.start_s;
    result.steps = integ.getNumStepsTaken();
    return result;
}

}  // namespace forkbench

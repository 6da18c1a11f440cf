#include "bench/bump_test.h"

#include "bench/record_sampler.h"
#include "bench/run_integration.h"
#include "bench/run_start.h"
#include "common/errors.h"

#include <cmath>
#include <memory>
#include <sstream>

namespace forkbench {

using namespace SimTK;

namespace {

double frontAxleX(const ForkliftModel& model, const State& s) {
    double x = 0;
    int n = 0;
    for (const auto& st : model.stations())
        if (st.spec->axle == "front") {
            x += model.matter().getMobilizedBody(st.wheel).getBodyOriginLocation(s)[0];
            ++n;
        }
    return x / n;
}

/// Largest penetration of a front tyre into the obstacle (negative: the gap). Position stage.
double frontObstaclePenetration(const ForkliftModel& model, const State& s) {
    double deepest = -1e300;
    for (const auto& st : model.stations()) {
        if (st.spec->axle != "front") continue;
        for (int i : st.tyreIndices)
            deepest = std::max(deepest, model.contacts().calcObstaclePenetration(s, static_cast<std::size_t>(i)));
    }
    return deepest;
}

}  // namespace

BumpTestResult runBumpTest(const ForkliftModel& model, const TestDefinition& test, const BumpTestOptions& options) {
    auto say = [&](const std::string& m) { if (options.progress) options.progress(m); };
    BumpTestResult result;
    const VehicleSpec& spec = model.spec();

    // The record starts at t0; the obstacle is placed margin_s before it.
    const double V = test.speed_mps();
    const double fs = test.sample_rate_hz;
    const double t0 = spec.drive.ramp_s + spec.drive.settle_s;
    const double tPlace = std::max(spec.drive.ramp_s, t0 - options.margin_s);
    RunStart start = startRunAtSpeed(model, V, tPlace, options.maxSteps, say);
    result.equilibrium = start.equilibrium;
    result.statics = start.statics;
    result.rollingRadius_m = start.rollingRadius_m;
    const double start_s = start.start_s;
    Integrator& integ = *start.integrator;
    TimeStepper& stepper = *start.stepper;
    const State& rest = result.equilibrium;

    // Place the obstacle where the front axle will be x_position_m short of it at t0.
    State placed = integ.getState();
    model.system().realize(placed, Stage::Position);
    const double axleAtT0 = frontAxleX(model, placed) + V * (t0 - tPlace);
    model.contacts().setObstacleOffset(placed, axleAtT0 + test.obstacle.x_position_m);
    model.system().realize(placed, Stage::Position);
    stepper.initialize(placed);

    // Probe: find the first front contact to a small fraction of a sample, so the record
    // grid has a fixed phase relative to it (the sampled impact peak then varies
    // smoothly with the parameters, which the calibration needs).
    say("approach");
    const double dt = 1.0 / fs;
    const double latest = t0 + test.front_impact_time_s + options.margin_s;
    // Restart points for the record, one every `keepEvery` samples (a State copy is
    // costly: keep few).
    const long keepEvery = std::max(1L, std::lround(0.02 * fs));
    std::vector<State> restartPoints{placed};
    double previousGap = -frontObstaclePenetration(model, placed);
    double contact = -1;
    // Far from the obstacle the probe strides from restart point to restart point: every
    // report costs the integrator a full realization, while its internal steps do not depend
    // on the report times (but the first, see below), so the skipped samples change nothing:
    // the kept states and the samples around the contact are the same as sample by sample. It goes sample by sample
    // once the gap is within reach of a few strides at a generous closing speed.
    const double strideGap_m = 3.0 * (1.5 * V + 0.5) * static_cast<double>(keepEvery) * dt;
    for (long k = 0; contact < 0;) {
        // The first report is the next sample either way: CPodes sizes its first step by it.
        const long next = k > 0 && previousGap > strideGap_m ? (k / keepEvery + 1) * keepEvery : k + 1;
        const double tPrevious = tPlace + static_cast<double>(k) * dt;
        const double t = tPlace + static_cast<double>(next) * dt;
        k = next;
        if (t > latest)
            throw ComputationError("the front tyres did not touch the obstacle by t = " + std::to_string(latest) +
                                   " s (expected near " + std::to_string(t0 + test.front_impact_time_s) +
                                   " s): check obstacle.x_position_m and front_impact_time_s");
        advanceTo(stepper, integ, t, options.maxSteps);
        const State& sample = integ.getState();
        model.system().realize(sample, Stage::Position);
        const double gap = -frontObstaclePenetration(model, sample);
        if (gap <= 0) contact = t - (t - tPrevious) * (-gap) / (previousGap - gap);  // linear in the gap
        previousGap = gap;
        if (k % keepEvery == 0) restartPoints.push_back(sample);
    }
    const double recordStart = contact - test.front_impact_time_s;
    const double firstSample = recordStart - options.padding_s;
    if (firstSample < tPlace) {
        std::ostringstream msg;
        msg << "the first front contact at t = " << contact << " s comes too early: the record (and its filter "
            << "padding) would start at t = " << firstSample << " s, before the obstacle was placed at t = " << tPlace
            << " s; check obstacle.x_position_m and front_impact_time_s";
        throw ComputationError(msg.str());
    }
    // Restart from the last kept state before the first sample.
    std::size_t from = 0;
    while (from + 1 < restartPoints.size() && restartPoints[from + 1].getTime() <= firstSample) ++from;
    stepper.initialize(restartPoints[from]);
    restartPoints.clear();

    const std::size_t n = test.sampleCount();
    const long pad = std::lround(options.padding_s * fs);
    const long total = static_cast<long>(n) + 2 * pad;
    RecordSampler record(model, rest, static_cast<std::size_t>(total),
                         recordStart + static_cast<double>(total - 1 - pad) * dt, stepper, integ, options.maxSteps);
    say("record");
    for (long k = 0; k < total; ++k) {
        const double t = recordStart + static_cast<double>(k - pad) * dt;
        const State& sample = record.sampleAt(t);
        if (options.onSample) options.onSample(sample);
        if (k % static_cast<long>(fs / 2) == 0)
            say("recorded " + std::to_string(static_cast<int>(100.0 * k / total)) + " %");
    }
    const double tEnd = record.lastTime();
    record.finish(static_cast<std::size_t>(pad), n, fs, test.lowpass_hz, options.lowpassOrder, result.channels,
                  result.loads);
    result.recordStart_s = recordStart;
    result.frontContact_s = contact;
    result.simulatedTime_s = tEnd - start_s;
    result.steps = integ.getNumStepsTaken();
    return result;
}

}  // namespace forkbench

// One bump run of a bundled test, timed: wall seconds per simulated second (the span
// integrated: run-up or rolling start, approach and record) and wall seconds per run, as
// medians of N runs, and the pk1 difference to a tight-tolerance reference run (accuracy
// 1e-6, maximum step 0.25 ms). Given a braking test.json, one braking run the same way,
// with its stopping distance and mean deceleration against the tight run; given a lift cycle,
// one lift cycle, with its highest lift and peak chain tension against the tight run.
//
//   ./build/benchmarks/bump_run_benchmark [vehicle.json] [test folder] [runs] [--no-reference]
//
// --no-reference skips the tight run (for profiling the timed runs alone, e.g. under
// valgrind --tool=callgrind with runs = 1).
#include "measurement/braking_simulation.h"
#include "measurement/lift_cycle_simulation.h"
#include "measurement/simulation.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace {

/// Medians over `runs` timed calls of `simulate` (returning an outcome with `run`).
struct Timing {
    double wallPerRun_s = 0, wallPerSimulated = 0;
};

template <class Outcome, class Simulate>
Timing timeRuns(int runs, const Simulate& simulate, Outcome& last) {
    std::vector<double> ratios, walls;
    for (int i = 0; i < runs; ++i) {
        const forkbench::Stopwatch stopwatch;
        last = simulate();
        const double wall = stopwatch.elapsed_s();
        ratios.push_back(wall / last.run.simulatedTime_s);
        walls.push_back(wall);
        const SimTK::State& y = last.run.equilibrium;
        std::printf("run %d: %.3f s wall for %.2f s simulated (%.3f s/s), %ld steps, state %d q %d u %d z\n", i + 1,
                    wall, last.run.simulatedTime_s, ratios.back(), last.run.steps, y.getNQ(), y.getNU(), y.getNZ());
    }
    std::sort(ratios.begin(), ratios.end());
    std::sort(walls.begin(), walls.end());
    return {walls[walls.size() / 2], ratios[ratios.size() / 2]};
}

/// The vehicle at the tight tolerance of the reference runs.
forkbench::VehicleSpec tightTolerance(forkbench::VehicleSpec vehicle) {
    vehicle.solver.accuracy = 1e-6;
    vehicle.solver.max_step_s = 2.5e-4;
    return vehicle;
}

/// A braking test.json: the same timing, and the stopping distance and mean deceleration
/// against the tight-tolerance run.
int benchmarkBraking(const forkbench::VehicleSpec& vehicle, const forkbench::TestDefinition& test, int runs,
                     bool withReference) {
    using namespace forkbench;
    BrakingOutcome last;
    const Timing t = timeRuns(runs, [&] { return simulateBrakingTest(vehicle, test); }, last);
    std::printf("median %.3f s wall per run, %.3f s wall per simulated second (braking test)\n", t.wallPerRun_s,
                t.wallPerSimulated);
    if (!withReference) return 0;
    const BrakingOutcome reference = simulateBrakingTest(tightTolerance(vehicle), test);
    const BrakingFeatures &f = last.features, &r = reference.features;
    std::printf("stopping distance %.4f vs reference %.4f m (%+.3f %%); mean deceleration %.4f vs %.4f m/s^2 (%+.3f %%)\n",
                f.stoppingDistance_m, r.stoppingDistance_m,
                100.0 * (f.stoppingDistance_m - r.stoppingDistance_m) / r.stoppingDistance_m, f.meanDeceleration_mps2,
                r.meanDeceleration_mps2,
                100.0 * (f.meanDeceleration_mps2 - r.meanDeceleration_mps2) / r.meanDeceleration_mps2);
    return 0;
}

/// A lift cycle: the same timing, and the highest lift and the chains' peak tension against
/// the tight-tolerance run.
int benchmarkLiftCycle(const forkbench::VehicleSpec& vehicle, const forkbench::TestDefinition& test, int runs,
                       bool withReference) {
    using namespace forkbench;
    LiftCycleOutcome last;
    const Timing t = timeRuns(runs, [&] { return simulateLiftCycle(vehicle, test); }, last);
    std::printf("median %.3f s wall per run, %.3f s wall per simulated second (lift cycle)\n", t.wallPerRun_s,
                t.wallPerSimulated);
    if (!withReference) return 0;
    const LiftCycleOutcome reference = simulateLiftCycle(tightTolerance(vehicle), test);
    const LiftCycleFeatures &f = last.features, &r = reference.features;
    std::printf("max lift %.4f vs reference %.4f m (%+.3f %%); peak chain tension %.1f vs %.1f N (%+.3f %%); "
                "peak end-stop force %.0f vs %.0f N\n",
                f.maxLift_m, r.maxLift_m, 100.0 * (f.maxLift_m - r.maxLift_m) / r.maxLift_m, f.maxChainTension_N,
                r.maxChainTension_N, 100.0 * (f.maxChainTension_N - r.maxChainTension_N) / r.maxChainTension_N,
                f.peakStopForce_N, r.peakStopForce_N);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace forkbench;
    const std::string vehicleFile = argc > 1 ? argv[1] : "data/vehicles/traigo80/vehicle.json";
    const std::string testDir = argc > 2 ? argv[2] : "data/tests/traigo80-bump-11kmh";
    const int runs = argc > 3 ? std::stoi(argv[3]) : 3;
    const bool withReference = !(argc > 4 && std::string(argv[4]) == "--no-reference");
    const VehicleSpec vehicle = readVehicleSpec(vehicleFile);
    const TestDefinition test = readTestDefinition(testDir);
    if (test.kind == TestKind::Braking) return benchmarkBraking(vehicle, test, runs, withReference);
    if (test.kind == TestKind::LiftCycle) return benchmarkLiftCycle(vehicle, test, runs, withReference);
    SimulationOptions options;
    options.computeModes = false;  // the dynamic run alone

    SimulationOutcome last;
    const Timing timing = timeRuns(runs, [&] { return simulateBumpTest(vehicle, test, options); }, last);
    const double median = timing.wallPerSimulated;
    std::printf("median %.3f s wall per run (drive start \"%s\")\n", timing.wallPerRun_s,
                toString(vehicle.drive.start).c_str());

    if (!withReference) {
        std::printf("median %.3f s wall per simulated second (goal 0.1); pk1 %.4f, pk2 %.4f m/s^2 (no reference run)\n",
                    median, last.pk1.value_mps2, last.pk2.value_mps2);
        return 0;
    }
    const SimulationOutcome reference = simulateBumpTest(tightTolerance(vehicle), test, options);
    const double pk1Error = 100.0 * (last.pk1.value_mps2 - reference.pk1.value_mps2) / reference.pk1.value_mps2;
    std::printf("median %.3f s wall per simulated second (goal 0.1); pk1 %.4f vs reference %.4f m/s^2 "
                "(%+.3f %%, target within 1 %%); pk2 %.4f vs %.4f (%+.3f %%)\n",
                median, last.pk1.value_mps2, reference.pk1.value_mps2, pk1Error, last.pk2.value_mps2,
                reference.pk2.value_mps2,
                100.0 * (last.pk2.value_mps2 - reference.pk2.value_mps2) / reference.pk2.value_mps2);
    return 0;
}

// One bump run of a bundled test, timed: wall seconds per simulated second (the span
// integrated: run-up or rolling start, approach and record) and wall seconds per run, as
// medians of N runs, and the pk1 difference to a
// tight-tolerance reference run (accuracy 1e-6, maximum step 0.25 ms).
//
//   ./build/benchmarks/bump_run_benchmark [vehicle.json] [test folder] [runs] [--no-reference]
//
// --no-reference skips the tight run (for profiling the timed runs alone, e.g. under
// valgrind --tool=callgrind with runs = 1).
#include "measurement/simulation.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    using namespace forkbench;
    const std::string vehicleFile = argc > 1 ? argv[1] : "data/vehicles/traigo80/vehicle.json";
    const std::string testDir = argc > 2 ? argv[2] : "data/tests/traigo80-bump-11kmh";
    const int runs = argc > 3 ? std::stoi(argv[3]) : 3;
    const bool withReference = !(argc > 4 && std::string(argv[4]) == "--no-reference");
    const VehicleSpec vehicle = readVehicleSpec(vehicleFile);
    const TestDefinition test = readTestDefinition(testDir);
    SimulationOptions options;
    options.computeModes = false;  // the dynamic run alone

    std::vector<double> ratios, walls;
    SimulationOutcome last;
    for (int i = 0; i < runs; ++i) {
        const Stopwatch stopwatch;
        last = simulateBumpTest(vehicle, test, options);
        const double wall = stopwatch.elapsed_s();
        ratios.push_back(wall / last.run.simulatedTime_s);
        walls.push_back(wall);
        std::printf("run %d: %.3f s wall for %.2f s simulated (%.3f s/s), %ld steps\n", i + 1, wall,
                    last.run.simulatedTime_s, ratios.back(), last.run.steps);
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2];
    std::sort(walls.begin(), walls.end());
    std::printf("median %.3f s wall per run (drive start \"%s\")\n", walls[walls.size() / 2],
                toString(vehicle.drive.start).c_str());

    if (!withReference) {
        std::printf("median %.3f s wall per simulated second (goal 0.1); pk1 %.4f, pk2 %.4f m/s^2 (no reference run)\n",
                    median, last.pk1.value_mps2, last.pk2.value_mps2);
        return 0;
    }
    VehicleSpec tight = vehicle;
    tight.solver.accuracy = 1e-6;
    tight.solver.max_step_s = 2.5e-4;
    const SimulationOutcome reference = simulateBumpTest(tight, test, options);
    const double pk1Error = 100.0 * (last.pk1.value_mps2 - reference.pk1.value_mps2) / reference.pk1.value_mps2;
    std::printf("median %.3f s wall per simulated second (goal 0.1); pk1 %.4f vs reference %.4f m/s^2 "
                "(%+.3f %%, target within 1 %%); pk2 %.4f vs %.4f (%+.3f %%)\n",
                median, last.pk1.value_mps2, reference.pk1.value_mps2, pk1Error, last.pk2.value_mps2,
                reference.pk2.value_mps2,
                100.0 * (last.pk2.value_mps2 - reference.pk2.value_mps2) / reference.pk2.value_mps2);
    return 0;
}

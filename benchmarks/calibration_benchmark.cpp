// Speed of `forkbench calibrate` on the published problem (the study's eq. 3-4, 20 unknowns,
// the bundled spec) with the bundled Traigo 80 and dataset. Target: within 5 minutes wall on
// the project's 2-core machine with --jobs 2; the project's goal is 1 minute.
//
// Run by hand:  calibration_benchmark [--runs N] [--jobs J] [--algorithm A] [--objective O]
//                                     [--max-evals N] [--breakdown]
// Every run starts from an empty output folder. Prints each run (wall time, evaluations, the
// three target errors) and the median wall time. --breakdown first times one evaluation
// (the shortened record with modes) and the measured-data pitch estimator that
// simulateBumpTest also runs on the simulated hubs.
#include "calibration/calibration_run.h"
#include "measurement/measured_dataset.h"
#include "calibration/objective.h"
#include "calibration/parameter_map.h"
#include "measurement/pitch_identification.h"
#include "common/errors.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
const std::string kDataset = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";

void timeOneEvaluation() {
    const VehicleSpec vehicle = readVehicleSpec(kVehicle);
    const MeasuredDataset dataset = readMeasuredDataset(kDataset);
    const CalibrationSpec spec = readDefaultCalibrationSpec();
    const ParameterMap map(spec, vehicle);
    const CalibrationProblem problem(vehicle, dataset.test, calcMeasuredTargets(dataset, vehicle.wheelbase_m()), map,
                                     spec, ObjectiveKind::Published);
    Stopwatch stopwatch;
    const SimulationOutcome o = problem.simulate(map.initialPhysical(), false);
    const double evaluation = stopwatch.elapsed_s();
    stopwatch.restart();
    identifyPitchAndBounce(o.run.channels, o.windows.frontImpact_s, {o.windows.frontImpact_s, o.windows.rearImpact_s});
    const double estimator = stopwatch.elapsed_s();
    stopwatch.restart();
    problem.simulate(map.initialPhysical(), true);
    const double whole = stopwatch.elapsed_s();
    std::printf("one evaluation: %.2f s wall (record %.2f s of %.2f s, %ld steps); of which the signal pitch "
                "estimator %.3f s; whole record %.2f s\n",
                evaluation, problem.evaluationTest().record_length_s, problem.test().record_length_s, o.run.steps,
                estimator, whole);
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 3;
    CalibrationRunOptions options;
    options.vehicleFile = kVehicle;
    options.testFolder = kDataset;
    options.jobs = 2;
    bool breakdown = false;
    for (int i = 1; i < argc; ++i) {
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", name);
                std::exit(2);
            }
            return argv[++i];
        };
        if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(value("--runs"));
        else if (!std::strcmp(argv[i], "--jobs")) options.jobs = std::atoi(value("--jobs"));
        else if (!std::strcmp(argv[i], "--algorithm")) options.algorithm = value("--algorithm");
        else if (!std::strcmp(argv[i], "--objective")) options.objective = value("--objective");
        else if (!std::strcmp(argv[i], "--max-evals")) options.maxEvaluations = std::atoi(value("--max-evals"));
        else if (!std::strcmp(argv[i], "--breakdown")) breakdown = true;
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    try {
        if (breakdown) timeOneEvaluation();
        std::vector<double> walls;
        const std::string base = (std::filesystem::temp_directory_path() / "forkbench_calibration_benchmark").string();
        for (int r = 0; r < runs; ++r) {
            options.outFolder = base + "/run" + std::to_string(r);
            std::filesystem::remove_all(options.outFolder);
            const Stopwatch stopwatch;
            const CalibrationRunSummary s = runCalibration(options);
            walls.push_back(stopwatch.elapsed_s());
            std::printf("run %d: %.1f s wall, %d evaluations, pk1 %+.2f %%, pk2 %+.2f %%, pitch %+.2f %% (%s)\n", r + 1,
                        walls.back(), s.evaluations, s.pk1Error_pct, s.pk2Error_pct, s.pitchError_pct,
                        s.status.c_str());
            std::fflush(stdout);
        }
        std::fflush(stdout);
        if (walls.empty()) return 0;
        std::sort(walls.begin(), walls.end());
        std::printf("%s / %s, %d jobs: median %.1f s over %d runs (target 300 s, goal 60 s)\n",
                    options.algorithm.c_str(), options.objective.c_str(), options.jobs, walls[walls.size() / 2], runs);
        std::filesystem::remove_all(base);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "calibration_benchmark: %s\n", e.what());
        return 1;
    }
    return 0;
}

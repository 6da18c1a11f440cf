// Speed of `forkbench calibrate` on the published problem (the study's eq. 3-4, 20 unknowns,
// the bundled spec) with the bundled Traigo 80 and dataset. Target: within 5 minutes wall on
// the project's 2-core machine with --jobs 2; the project's goal is 1 minute.
//
// Run by hand:  calibration_benchmark [--runs N] [--jobs J] [--algorithm A] [--objective O]
//                                     [--max-evals N] [--breakdown] [--update-reference]
// Every run starts from an empty output folder. Prints each run (wall time, evaluations, the
// target errors, the held-out record before and after) and the median wall time.
// A regression guard: the results (not the times) of each objective are kept in
// benchmarks/calibration_reference.json and compared on every run; a change beyond 0.05
// percentage points on a target, 1e-4 on the held-out relative RMS, or in the evaluation
// count fails the benchmark (exit 1) naming the figure. A deliberate change is recorded with
// --update-reference, and its reason goes into the commit message. --breakdown first times one evaluation
// (the shortened record with modes) and the measured-data pitch estimator that
// simulateBumpTest also runs on the simulated hubs.
#include "calibration/calibration_run.h"
#include "measurement/measured_dataset.h"
#include "calibration/objective.h"
#include "calibration/parameter_map.h"
#include "measurement/pitch_identification.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/stopwatch.h"

#include <cmath>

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
const std::string kReference = std::string(FORKBENCH_SOURCE_DIR) + "/benchmarks/calibration_reference.json";

/// The figures the guard compares, from a run's summary and calibration.json.
nlohmann::json resultFigures(const CalibrationRunSummary& s, const std::string& outFolder) {
    nlohmann::json f = {{"evaluations", s.evaluations},
                        {"pk1_error_pct", s.pk1Error_pct},
                        {"pk2_error_pct", s.pk2Error_pct},
                        {"pitch_error_pct", s.pitchError_pct}};
    if (std::isfinite(s.bounceError_pct)) f["bounce_error_pct"] = s.bounceError_pct;
    const nlohmann::json c = readJsonFile(outFolder + "/calibration.json");
    if (c.contains("record") && c["record"].is_object()) {
        f["heldout_relative_rms_initial"] = std::sqrt(c["record"]["heldout"]["initial"]["relative_mean_square"].get<double>());
        f["heldout_relative_rms_calibrated"] =
            std::sqrt(c["record"]["heldout"]["calibrated"]["relative_mean_square"].get<double>());
    }
    return f;
}

/// The differences of `now` from `reference` beyond the guard's tolerances, one line each.
std::vector<std::string> compareFigures(const nlohmann::json& reference, const nlohmann::json& now) {
    std::vector<std::string> out;
    for (const auto& [key, value] : reference.items()) {
        if (!now.contains(key)) {
            out.push_back(key + ": missing (reference " + value.dump() + ")");
            continue;
        }
        const double a = value.get<double>(), b = now[key].get<double>();
        const double tolerance = key == "evaluations" ? 0.0 : key.rfind("heldout", 0) == 0 ? 1e-4 : 0.05;
        if (!(std::fabs(a - b) <= tolerance))
            out.push_back(key + ": " + now[key].dump() + " against the reference " + value.dump());
    }
    return out;
}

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
    bool breakdown = false, updateReference = false;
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
        else if (!std::strcmp(argv[i], "--update-reference")) updateReference = true;
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    try {
        if (breakdown) timeOneEvaluation();
        std::vector<double> walls;
        nlohmann::json figures;
        const std::string base = (std::filesystem::temp_directory_path() / "forkbench_calibration_benchmark").string();
        for (int r = 0; r < runs; ++r) {
            options.outFolder = base + "/run" + std::to_string(r);
            std::filesystem::remove_all(options.outFolder);
            const Stopwatch stopwatch;
            const CalibrationRunSummary s = runCalibration(options);
            walls.push_back(stopwatch.elapsed_s());
            figures = resultFigures(s, options.outFolder);
            std::printf("run %d: %.1f s wall, %s\n  %s; %s\n", r + 1, walls.back(), figures.dump().c_str(),
                        s.status.c_str(), s.verdict.c_str());
            std::fflush(stdout);
        }
        std::fflush(stdout);
        if (walls.empty()) return 0;
        std::sort(walls.begin(), walls.end());
        std::printf("%s, %d jobs: median %.1f s over %d runs (target 60 s)\n", options.objective.c_str(),
                    options.jobs, walls[walls.size() / 2], runs);
        std::filesystem::remove_all(base);
        // The guard: the figures of this objective (and evaluation cap) against the kept ones.
        const std::string key = options.objective + (options.algorithm.empty() ? "" : "/" + options.algorithm) +
                                (options.maxEvaluations ? "/max-evals " + std::to_string(*options.maxEvaluations) : "");
        nlohmann::json reference = std::filesystem::exists(kReference) ? readJsonFile(kReference) : nlohmann::json::object();
        if (updateReference) {
            reference[key] = figures;
            writeJsonFile(kReference, reference);
            std::printf("reference for \"%s\" written to %s\n", key.c_str(), kReference.c_str());
        } else if (!reference.contains(key)) {
            std::printf("no reference for \"%s\" in %s (record one with --update-reference)\n", key.c_str(),
                        kReference.c_str());
        } else {
            const std::vector<std::string> changed = compareFigures(reference[key], figures);
            for (const std::string& c : changed) std::fprintf(stderr, "calibration_benchmark: REGRESSION %s\n", c.c_str());
            if (!changed.empty()) return 1;
            std::printf("results match the reference for \"%s\"\n", key.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "calibration_benchmark: %s\n", e.what());
        return 1;
    }
    return 0;
}

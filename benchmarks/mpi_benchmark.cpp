// The heavy commands on threads and on MPI ranks: wall time, the speed-up, and what MPI
// costs per simulation, each command on the bundled Traigo 80 data:
//   campaign   a plan of the bump test at speeds spread over 8-14 km/h (cases of different
//              cost, as a real programme has); figure: cases per hour
//   calibrate  the record objective with --max-evals 40 (two Levenberg-Marquardt iterations
//              of 20 finite-difference columns, then the chosen point's runs on rank 0)
//   diagnose   --fast --max-evals 8 from the bundled vehicle (the base fit, seven candidates'
//              screenings and fits)
//
// Run by hand:  mpi_benchmark [--command campaign|calibrate|diagnose] [--cases N] [--runs R]
// Configurations, each from an empty output folder, R runs each (median reported):
//   threads 1      forkbench CMD --jobs 1
//   threads 2      forkbench CMD --jobs 2
//   mpi 1 worker   mpirun -np 2 forkbench CMD --jobs 1   (rank 0 dispatches and waits)
//   mpi 2 workers  mpirun -np 3 forkbench CMD --jobs 1
// Every configuration's result file (campaign.csv, calibration.json, diagnosis.json) must
// equal the first's, or the benchmark fails. "MPI cost per simulation" is (wall of mpi with
// k workers - wall of threads k) / simulations: the launch, the messages and rank 0's
// bookkeeping, on the same number of simulating cores.
#include "common/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string writePlan(const fs::path& dir, int cases) {
    std::string text = "{\"cases\": [";
    for (int k = 0; k < cases; ++k) {
        const double speed = 8.0 + 6.0 * k / std::max(1, cases - 1);
        text += std::string(k ? "," : "") + "{\"name\": \"c" + std::to_string(k) + "\", \"vehicle\": \"" +
                FORKBENCH_DATA_DIR + "/vehicles/traigo80/vehicle.json\", \"test\": \"" + FORKBENCH_DATA_DIR +
                "/tests/traigo80-bump-11kmh\", \"overrides\": {\"speed_kmh\": " + std::to_string(speed) + "}}";
    }
    text += "]}";
    const fs::path plan = dir / "plan.json";
    std::ofstream(plan) << text;
    return plan.string();
}

/// A command to time: its arguments (without --out and --jobs), the file that must not
/// change, and the simulations it runs (for the per-simulation figures).
struct Workload {
    std::string arguments;
    std::string resultFile;
    int simulations = 0;
    const char* unit;
};

Workload makeWorkload(const std::string& command, const fs::path& dir, int cases) {
    const std::string vehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
    const std::string test = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";
    if (command == "campaign") return {"campaign --plan '" + writePlan(dir, cases) + "'", "campaign.csv", cases, "cases"};
    if (command == "calibrate")
        return {"calibrate --vehicle '" + vehicle + "' --test '" + test + "' --max-evals 40", "calibration.json", 0,
                "evaluations"};
    if (command == "diagnose")
        return {"diagnose --vehicle '" + vehicle + "' --test '" + test + "' --fast --max-evals 8", "diagnosis.json", 0,
                "evaluations"};
    return {};
}

/// The simulations a calibrate or diagnose run counted (timing.json's "evaluations").
int countedEvaluations(const fs::path& out) {
    const std::string timing = readText(out / "timing.json");
    const std::size_t at = timing.find("\"evaluations\"");
    return at == std::string::npos ? 0 : std::atoi(timing.c_str() + timing.find(':', at) + 1);
}

struct Configuration {
    const char* name;
    int ranks;  // 0: no mpirun
    int jobs;
};

}  // namespace

int main(int argc, char** argv) {
    int cases = 16, runs = 3;
    std::string commandName = "campaign";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cases") && i + 1 < argc) cases = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--command") && i + 1 < argc) commandName = argv[++i];
        else {
            std::fprintf(stderr, "usage: mpi_benchmark [--command campaign|calibrate|diagnose] [--cases N] [--runs R]\n");
            return 2;
        }
    }
    const fs::path dir = fs::temp_directory_path() / "forkbench_mpi_benchmark";
    fs::remove_all(dir);
    fs::create_directories(dir);
    Workload work = makeWorkload(commandName, dir, cases);
    if (work.arguments.empty()) {
        std::fprintf(stderr, "mpi_benchmark: --command %s (expected campaign, calibrate or diagnose)\n", commandName.c_str());
        return 2;
    }
    const std::vector<Configuration> configurations{
        {"threads 1", 0, 1}, {"threads 2", 0, 2}, {"mpi 1 worker", 2, 1}, {"mpi 2 workers", 3, 1}};
    std::string reference;
    std::vector<double> medians;
    for (const Configuration& c : configurations) {
        std::vector<double> walls;
        for (int r = 0; r < runs; ++r) {
            const fs::path out = dir / "out";
            fs::remove_all(out);
            std::string command = std::string("'") + FORKBENCH_EXECUTABLE + "' " + work.arguments + " --out '" +
                                  out.string() + "' --jobs " + std::to_string(c.jobs) + " > /dev/null 2>&1";
            if (c.ranks > 0)
                command = std::string(FORKBENCH_MPIEXEC) + " -np " + std::to_string(c.ranks) +
                          " --oversubscribe --allow-run-as-root " + command;
            const forkbench::Stopwatch clock;
            const int status = std::system(command.c_str());
            walls.push_back(clock.elapsed_s());
            // calibrate exits 1 when the short fit misses the targets: a result all the same.
            if (status != 0 && !(commandName == "calibrate" && WIFEXITED(status) && WEXITSTATUS(status) == 1)) {
                std::fprintf(stderr, "%s: the command failed (status %d): %s\n", c.name, status, command.c_str());
                return 1;
            }
            if (work.simulations == 0) work.simulations = countedEvaluations(out);
            const std::string table = readText(out / work.resultFile);
            if (reference.empty()) reference = table;
            if (table.empty() || table != reference) {
                std::fprintf(stderr, "%s: %s differs from the first configuration's\n", c.name, work.resultFile.c_str());
                return 1;
            }
        }
        std::sort(walls.begin(), walls.end());
        const double median = walls[walls.size() / 2];
        medians.push_back(median);
        std::printf("%-14s median %7.2f s over %d runs: %7.0f %s/hour\n", c.name, median, runs,
                    3600.0 * work.simulations / median, work.unit);
    }
    std::printf("speed-up, threads 2 over 1: %.2f; mpi 2 workers over 1: %.2f\n", medians[0] / medians[1],
                medians[2] / medians[3]);
    std::printf("%s: %d %s; MPI cost per simulation: %.3f s with 1 worker, %.3f s with 2 (against threads on as "
                "many cores)\n",
                commandName.c_str(), work.simulations, work.unit, (medians[2] - medians[0]) / work.simulations,
                (medians[3] - medians[1]) / work.simulations);
    fs::remove_all(dir);
    return 0;
}

// Throughput of `forkbench campaign`: cases per hour on threads and on MPI ranks, the
// speed-up, and what MPI costs per case, on a plan of the bundled Traigo 80 bump test at
// speeds spread over 8-14 km/h (cases of different cost, as a real programme has).
//
// Run by hand:  campaign_benchmark [--cases N] [--runs R]
// Configurations, each from an empty output folder, R runs each (median reported):
//   threads 1      forkbench campaign --jobs 1
//   threads 2      forkbench campaign --jobs 2
//   mpi 1 worker   mpirun -np 2 forkbench campaign --jobs 1   (rank 0 schedules only)
//   mpi 2 workers  mpirun -np 3 forkbench campaign --jobs 1
// Every configuration's campaign.csv must equal the first's, or the benchmark fails.
// "MPI cost per case" is (wall of mpi with k workers - wall of threads k) / cases: the
// launch, the messages and rank 0's bookkeeping, on the same number of simulating cores.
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

struct Configuration {
    const char* name;
    int ranks;  // 0: no mpirun
    int jobs;
};

}  // namespace

int main(int argc, char** argv) {
    int cases = 16, runs = 3;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cases") && i + 1 < argc) cases = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: campaign_benchmark [--cases N] [--runs R]\n");
            return 2;
        }
    }
    const fs::path dir = fs::temp_directory_path() / "forkbench_campaign_benchmark";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string plan = writePlan(dir, cases);
    const std::vector<Configuration> configurations{
        {"threads 1", 0, 1}, {"threads 2", 0, 2}, {"mpi 1 worker", 2, 1}, {"mpi 2 workers", 3, 1}};
    std::string reference;
    std::vector<double> medians;
    for (const Configuration& c : configurations) {
        std::vector<double> walls;
        for (int r = 0; r < runs; ++r) {
            const fs::path out = dir / "out";
            fs::remove_all(out);
            std::string command = std::string("'") + FORKBENCH_EXECUTABLE + "' campaign --plan '" + plan + "' --out '" +
                                  out.string() + "' --jobs " + std::to_string(c.jobs) + " > /dev/null 2>&1";
            if (c.ranks > 0)
                command = std::string(FORKBENCH_MPIEXEC) + " -np " + std::to_string(c.ranks) +
                          " --oversubscribe --allow-run-as-root " + command;
            const forkbench::Stopwatch clock;
            const int status = std::system(command.c_str());
            walls.push_back(clock.elapsed_s());
            if (status != 0) {
                std::fprintf(stderr, "%s: the campaign failed (status %d): %s\n", c.name, status, command.c_str());
                return 1;
            }
            const std::string table = readText(out / "campaign.csv");
            if (reference.empty()) reference = table;
            if (table != reference) {
                std::fprintf(stderr, "%s: campaign.csv differs from the first configuration's\n", c.name);
                return 1;
            }
        }
        std::sort(walls.begin(), walls.end());
        const double median = walls[walls.size() / 2];
        medians.push_back(median);
        std::printf("%-14s median %7.2f s over %d runs: %7.0f cases/hour\n", c.name, median, runs, 3600.0 * cases / median);
    }
    std::printf("speed-up, threads 2 over 1: %.2f; mpi 2 workers over 1: %.2f\n", medians[0] / medians[1],
                medians[2] / medians[3]);
    std::printf("MPI cost per case: %.3f s with 1 worker, %.3f s with 2 (against threads on as many cores)\n",
                (medians[2] - medians[0]) / cases, (medians[3] - medians[1]) / cases);
    fs::remove_all(dir);
    return 0;
}

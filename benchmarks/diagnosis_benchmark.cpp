// Speed of `forkbench diagnose` (the full mode, not --fast) on the bundled Traigo 80 and its
// dataset. Target: within 15 minutes wall on the project's 2-core machine with --jobs 2; the
// project's goal is 5 minutes.
//
// Run by hand:  diagnosis_benchmark [--runs N] [--jobs J] [--fast]
// Every run starts from an empty output folder; the last one's stays. Prints each run (wall time, evaluations, the
// verdict and its held-out gain) and the median wall time.
#include "diagnosis/diagnosis_run.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace forkbench;

int main(int argc, char** argv) {
    int runs = 3, jobs = 2;
    bool fast = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--jobs") && i + 1 < argc) jobs = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--fast")) fast = true;
        else {
            std::fprintf(stderr, "usage: diagnosis_benchmark [--runs N] [--jobs J] [--fast]\n");
            return 2;
        }
    }
    const std::string out = (std::filesystem::temp_directory_path() / "forkbench_diagnosis_benchmark").string();
    std::vector<double> walls;
    for (int r = 0; r < runs; ++r) {
        std::filesystem::remove_all(out);
        DiagnosisRunOptions o;
        o.vehicleFile = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
        o.testFolder = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";
        o.outFolder = out;
        o.jobs = jobs;
        o.fast = fast;
        const Stopwatch stopwatch;
        const DiagnosisRunSummary s = runDiagnosis(o);
        const double wall = stopwatch.elapsed_s();
        walls.push_back(wall);
        std::printf("run %d: %.1f s wall, %d evaluations over %d candidates, verdict %s (held-out gain %.2f %%)\n", r + 1,
                    wall, s.evaluations, s.candidates, s.cause.c_str(), s.gain_pct);
        std::fflush(stdout);
    }
    std::sort(walls.begin(), walls.end());
    std::printf("median %.1f s wall over %d run(s), --jobs %d%s\n", walls[walls.size() / 2], runs, jobs,
                fast ? ", --fast" : "");
    // The last run's files stay, to read its evidence (diagnosis.json).
    std::printf("last run's output: %s\n", out.c_str());
    return 0;
}

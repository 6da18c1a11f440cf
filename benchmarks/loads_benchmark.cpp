// Speed of the durability chain of `forkbench loads` (loads/durability_analysis.h): turning
// points with the hysteresis gate, rainflow counting with the residue, aggregation of the
// cycle list, range-mean matrix, level crossings, peak table and the DELs (m = 3, 5, 10)
// plus a Miner damage, on 10 channels x 10 min at 2 kHz (1.2 million samples per channel).
// The target is under 1 s on one core. CSV parsing is not part of the timed chain; with
// --csv the program also times reading the same data back from a CSV file, separately.
//
// Run by hand:  loads_benchmark [--runs N] [--csv] [--noise]
// --noise replaces the load-like signals by white noise, the worst case for the counters
// (two turning points in three samples). Prints every run and the median wall time.
#include "loads/durability_analysis.h"
#include "loads/time_history.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace forkbench;

namespace {

constexpr std::size_t kChannels = 10;
constexpr double kSampleRate_hz = 2000.0;
constexpr double kDuration_s = 600.0;

/// A load-like signal: a static offset, a slow manoeuvre component, a lightly damped
/// structural resonance driven by white noise (two-pole resonator), and sensor noise.
std::vector<double> makeLoadSignal(std::size_t samples, unsigned seed, bool whiteNoise) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> white(0.0, 1.0);
    const double dt = 1.0 / kSampleRate_hz;
    const double f_hz = 8.0 + seed, zeta = 0.05;
    const double r = std::exp(-zeta * 2 * M_PI * f_hz * dt);
    const double a1 = 2 * r * std::cos(2 * M_PI * f_hz * dt), a2 = -r * r;
    std::vector<double> x(samples);
    if (whiteNoise) {
        for (double& v : x) v = 1.0e3 * white(rng);
        return x;
    }
    double y1 = 0, y2 = 0;
    for (std::size_t k = 0; k < samples; ++k) {
        const double y = a1 * y1 + a2 * y2 + 40.0 * white(rng);
        y2 = y1;
        y1 = y;
        const double t = static_cast<double>(k) * dt;
        x[k] = 2.0e4 + 3.0e3 * std::sin(2 * M_PI * 0.05 * t) + y + 60.0 * white(rng);
    }
    return x;
}

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 7;
    bool withCsv = false, whiteNoise = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--csv") == 0) withCsv = true;
        else if (std::strcmp(argv[i], "--noise") == 0) whiteNoise = true;
        else {
            std::fprintf(stderr, "usage: %s [--runs N] [--csv] [--noise]\n", argv[0]);
            return 2;
        }
    }
    const auto samples = static_cast<std::size_t>(kDuration_s * kSampleRate_hz);
    TimeHistory history;
    history.time_s.resize(samples);
    for (std::size_t k = 0; k < samples; ++k) history.time_s[k] = static_cast<double>(k) / kSampleRate_hz;
    for (std::size_t c = 0; c < kChannels; ++c)
        history.channels.push_back(Channel{"load_" + std::to_string(c), "N", makeLoadSignal(samples, 1 + c, whiteNoise)});

    DurabilitySettings settings;  // the command's defaults: m = 3, 5, 10, n_eq = 1e6, h = 0
    settings.basquin = BasquinCurve(1.0e3, 1.0e6, 5.0);
    std::printf("loads chain: %zu channels x %zu samples (%.0f s at %.0f Hz), %s\n", kChannels, samples,
                kDuration_s, kSampleRate_hz, whiteNoise ? "white noise" : "load-like signals");

    std::vector<double> times, cpuTimes;
    for (int run = 0; run < runs; ++run) {
        const Stopwatch stopwatch;
        const double cpuStart = cpuSeconds();
        std::size_t reversals = 0, rows = 0;
        double del3 = 0;
        for (const Channel& c : history.channels) {
            const ChannelDurability r = analyseChannel(c, settings);
            reversals += r.reversalCount;
            rows += r.cycles.size();
            del3 += r.del[0];
        }
        times.push_back(stopwatch.elapsed_s());
        cpuTimes.push_back(cpuSeconds() - cpuStart);
        std::printf("  run %d: %.3f s wall, %.3f s CPU (%zu turning points, %zu rainflow rows, sum DEL3 %.6g)\n",
                    run + 1, times.back(), cpuTimes.back(), reversals, rows, del3);
    }
    // Wall time is what a user waits for; CPU time is steadier on a shared machine.
    std::printf("median of %d runs: %.3f s wall (%.1f ns per sample), %.3f s CPU\n", runs, median(times),
                1e9 * median(times) / static_cast<double>(samples * kChannels), median(cpuTimes));

    if (withCsv) {
        const std::string path =
            (std::filesystem::temp_directory_path() / "forkbench_loads_benchmark.csv").string();
        writeTimeHistoryCsv(path, history);
        const Stopwatch stopwatch;
        const TimeHistory back = readTimeHistoryCsv(path);
        std::printf("CSV parsing (separate, once): %.3f s for %zu x %zu values\n", stopwatch.elapsed_s(),
                    back.channels.size(), back.sampleCount());
        std::filesystem::remove(path);
    }
    return 0;
}

#pragma once
/// Wall-clock time of a piece of work, for timing.json and progress lines only: results never
/// depend on it (determinism rule, docs/interface.md).
#include <chrono>

namespace forkbench {

class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    /// Seconds since construction or the last restart().
    double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    void restart() { start_ = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point start_;
};

}  // namespace forkbench

#pragma once
/// A measured dataset with its runs in RPC III: the round-trip tests' copy of a CSV dataset.
#include "loads/rpc3.h"
#include "tests/scratch_dir.h"

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace forkbench::testing_rpc3 {

/// "run_07.rsp" for number 7 and suffix ".rsp": the dataset layout's run file name.
inline std::string runName(std::size_t number, const std::string& suffix) {
    std::ostringstream name;
    name << "run_" << (number < 10 ? "0" : "") << number << suffix;
    return name.str();
}

/// A copy of `source` (test.json, average.csv) whose runs are written as RPC III, float32,
/// in a fresh scratch folder named after `tag`.
inline std::string copyWithRpc3Runs(const std::string& source, const std::vector<TimeHistory>& runs,
                                    const std::string& tag) {
    namespace fs = std::filesystem;
    const fs::path dir = testing_scratch::scratchDir(tag);
    fs::remove_all(dir);
    fs::create_directories(dir / "runs");
    fs::copy_file(fs::path(source) / "test.json", dir / "test.json");
    fs::copy_file(fs::path(source) / "average.csv", dir / "average.csv");
    for (std::size_t r = 0; r < runs.size(); ++r) writeRpc3File((dir / "runs" / runName(r + 1, ".rsp")).string(), runs[r]);
    return dir.string();
}

}  // namespace forkbench::testing_rpc3

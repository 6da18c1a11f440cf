#pragma once
/// The result files of a command's output folder, for tests that compare two runs.
#include "common/output_folder.h"
#include "tests/support/process.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace forkbench::testing_process {

/// The files below `folder` whose name `keep` accepts: path relative to `folder` -> bytes.
/// Empty while the folder does not exist.
template <class Keep>
std::map<std::string, std::string> filesBelow(const std::string& folder, Keep keep) {
    namespace fs = std::filesystem;
    std::map<std::string, std::string> files;
    if (!fs::is_directory(folder)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file() && keep(entry.path().filename().string()))
            files[fs::relative(entry.path(), folder).string()] = testing_files::readFileText(entry.path().string());
    return files;
}

/// Every file below `folder` but timing.json, the only place for wall-clock figures, and the
/// folder's lock file (not a result: it names the process that wrote the folder).
inline std::map<std::string, std::string> resultFilesExceptTiming(const std::string& folder) {
    return filesBelow(folder, [](const std::string& name) { return name != "timing.json" && name != kOutputLockFile; });
}

/// What differs between the result files of two output folders (timing.json and the lock
/// aside): a file only one has, or the same file with other bytes; empty when they agree.
inline std::vector<std::string> resultFileDifferences(const std::string& first, const std::string& second) {
    const auto a = resultFilesExceptTiming(first), b = resultFilesExceptTiming(second);
    std::vector<std::string> differences;
    if (a.empty()) differences.push_back(first + " holds no result file");
    for (const auto& [name, bytes] : a) {
        const auto other = b.find(name);
        if (other == b.end()) differences.push_back(name + " is missing from " + second);
        else if (other->second != bytes) differences.push_back(name + " differs");
    }
    for (const auto& [name, bytes] : b)
        if (!a.count(name)) differences.push_back(name + " is missing from " + first);
    return differences;
}

/// `mpirun -np <ranks> forkbench args...` as a shell command (arguments quoted), for
/// runShellCommand: the MPI launcher CMake found, allowed to run as root and on more ranks
/// than cores.
inline std::string mpirunCommand(const std::string& mpiexec, int ranks, const std::vector<std::string>& args) {
    std::string command = mpiexec + " -np " + std::to_string(ranks) + " --oversubscribe --allow-run-as-root '" +
                          FORKBENCH_EXECUTABLE + "'";
    for (const std::string& a : args) command += " '" + a + "'";
    return command;
}

}  // namespace forkbench::testing_process

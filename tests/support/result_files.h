#pragma once
/// The result files of a command's output folder, for tests that compare two runs.
#include "common/output_folder.h"
#include "tests/support/process.h"

#include <filesystem>
#include <map>
#include <string>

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

}  // namespace forkbench::testing_process

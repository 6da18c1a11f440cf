#pragma once
/// The --out folder of a command: one command at a time writes into it, and a rerun starts
/// from none of that command's earlier results (docs/interface.md, "Output folders").
///
/// The lock is an advisory flock(2) on `<folder>/forkbench.lock`. The kernel drops it with
/// the last descriptor of the process that holds it, so a run killed by SIGKILL never keeps
/// its own --resume (or anyone else) out; no stale lock file has to be cleaned up by hand.
#include <string>
#include <vector>

namespace forkbench {

/// Name of the lock file every writing command holds in its --out folder.
inline constexpr const char* kOutputLockFile = "forkbench.lock";

/// Holds the lock on an output folder for its lifetime (creates the folder). A command takes
/// it once its inputs are read and checked (bad input leaves no folder behind), before it
/// removes earlier results or writes.
class OutputFolderLock {
public:
    /// @throws InputError naming the folder, the holder (its pid and command, as it wrote
    /// them into the lock file) and what to do, when another process holds the lock.
    OutputFolderLock(const std::string& folder, const std::string& command);
    ~OutputFolderLock();
    OutputFolderLock(OutputFolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    OutputFolderLock(const OutputFolderLock&) = delete;
    OutputFolderLock& operator=(const OutputFolderLock&) = delete;
    OutputFolderLock& operator=(OutputFolderLock&&) = delete;

private:
    int fd_ = -1;
};

/// Removes the named files or folders (recursively) inside `folder` when present, so results
/// of an earlier run of the same command cannot be taken for this run's.
/// @throws InputError naming the entry that could not be removed.
void removeEarlierResults(const std::string& folder, const std::vector<std::string>& names);

/// The same for every file in `folder` whose name ends in `extension` (".rsp"): results
/// whose name depends on an option of the earlier run.
void removeEarlierResultsWithExtension(const std::string& folder, const std::string& extension);

}  // namespace forkbench

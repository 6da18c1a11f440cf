// One command at a time writes an output folder, and a killed holder frees it
// (common/output_folder.h).
#include "common/errors.h"
#include "common/output_folder.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {
fs::path freshFolder(const std::string& tag) { return testing_scratch::freshScratchDir(tag, false); }

std::string lockMessage(const std::string& folder) {
    try {
        const OutputFolderLock lock(folder, "simulate");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// A child process that takes the lock, says so through a pipe and then waits to be killed.
pid_t startHolder(const std::string& folder) {
    int ready[2];
    if (pipe(ready) != 0) return -1;
    const pid_t pid = fork();
    if (pid == 0) {
        close(ready[0]);
        try {
            const OutputFolderLock lock(folder, "calibrate");
            const char ok = 1;
            if (write(ready[1], &ok, 1) != 1) _exit(3);
            for (;;) pause();
        } catch (...) {
            _exit(2);
        }
    }
    close(ready[1]);
    char ok = 0;
    const bool locked = read(ready[0], &ok, 1) == 1 && ok == 1;
    close(ready[0]);
    return locked ? pid : -1;
}
}  // namespace

TEST(OutputFolderLock, ASecondHolderIsRefusedWithTheFolderAndTheHolder) {
    const fs::path dir = freshFolder("lock_inproc");
    {
        const OutputFolderLock first(dir.string(), "loads");
        EXPECT_TRUE(fs::exists(dir / kOutputLockFile));
        const std::string msg = lockMessage(dir.string());
        EXPECT_NE(msg.find("--out " + dir.string()), std::string::npos) << msg;
        EXPECT_NE(msg.find("in use by pid " + std::to_string(getpid()) + ", forkbench loads"), std::string::npos) << msg;
        EXPECT_NE(msg.find("choose another --out"), std::string::npos) << msg;
    }
    EXPECT_EQ(lockMessage(dir.string()), "") << "released with its holder";
}

TEST(OutputFolderLock, RefusedWhileAnotherProcessHoldsItAndFreeOnceItIsKilled) {
    const fs::path dir = freshFolder("lock_kill");
    const pid_t holder = startHolder(dir.string());
    ASSERT_GT(holder, 0) << "the child could not take the lock";
    const std::string msg = lockMessage(dir.string());
    EXPECT_NE(msg.find("pid " + std::to_string(holder) + ", forkbench calibrate"), std::string::npos) << msg;
    // SIGKILL runs no destructor: the kernel drops the lock with the process, so the killed
    // run's own --resume is not locked out.
    kill(holder, SIGKILL);
    int status = 0;
    waitpid(holder, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(lockMessage(dir.string()), "");
    EXPECT_TRUE(fs::exists(dir / kOutputLockFile)) << "the file stays; only the lock went";
}

TEST(RemoveEarlierResults, RemovesTheNamedFilesAndFoldersAndTheExtension) {
    const fs::path dir = freshFolder("remove_results");
    fs::create_directories(dir / "candidates" / "rear_backlash");
    for (const char* name : {"damage.csv", "old.rsp", "new.rsp", "keep.txt", "candidates/rear_backlash/history.csv"})
        std::ofstream(dir / name) << "x\n";
    removeEarlierResults(dir.string(), {"damage.csv", "candidates", "absent.json"});
    removeEarlierResultsWithExtension(dir.string(), ".rsp");
    EXPECT_FALSE(fs::exists(dir / "damage.csv"));
    EXPECT_FALSE(fs::exists(dir / "candidates"));
    EXPECT_FALSE(fs::exists(dir / "old.rsp"));
    EXPECT_FALSE(fs::exists(dir / "new.rsp"));
    EXPECT_TRUE(fs::exists(dir / "keep.txt")) << "only the command's own results go";
    removeEarlierResultsWithExtension((dir / "missing").string(), ".rsp");  // no folder: nothing to do
}

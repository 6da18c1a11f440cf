#pragma once
/// Runs the forkbench executable as a child process (the command-line tests).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/file_text.h"

#include <cstdio>
#include <string>
#include <vector>

namespace forkbench::testing_process {

/// Starts `program args...` with stdout and stderr sent to the given files; returns its pid.
inline pid_t spawnProgram(const std::string& program, const std::vector<std::string>& args,
                          const std::string& stdoutFile, const std::string& stderrFile) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int out = open(stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(err, 2);
        std::vector<char*> argv;
        std::string exe = program;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

/// Starts `forkbench args...` with stdout and stderr sent to the given files; returns its pid.
inline pid_t spawnForkbench(const std::vector<std::string>& args, const std::string& stdoutFile,
                            const std::string& stderrFile) {
    return spawnProgram(FORKBENCH_EXECUTABLE, args, stdoutFile, stderrFile);
}

/// Exit code of a finished child (128 + signal when killed).
inline int waitExitCode(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + WTERMSIG(status);
}

struct Result {
    int code = -1;
    std::string out, err;
};

/// Runs a shell command; stdout and stderr together in `out`.
inline Result runShellCommand(const std::string& command) {
    Result r;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline Result runForkbench(const std::vector<std::string>& args, const std::string& scratch) {
    const pid_t pid = spawnForkbench(args, scratch + ".out", scratch + ".err");
    Result r;
    r.code = waitExitCode(pid);
    r.out = testing_files::readFileText(scratch + ".out");
    r.err = testing_files::readFileText(scratch + ".err");
    return r;
}

}  // namespace forkbench::testing_process

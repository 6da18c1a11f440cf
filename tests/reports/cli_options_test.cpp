// The options several commands share say the same thing in every command's --help
// (app/cli_options.h adds each of them with its one help text).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

/// `forkbench <command> --help`, stdout and stderr together; empty if it did not exit 0.
std::string helpOf(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen((std::string("'") + FORKBENCH_EXECUTABLE + "' " + command + " --help 2>&1").c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    const int status = ::pclose(pipe);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? out : std::string();
}

struct SharedOption {
    const char* help;
    std::vector<std::string> commands;
};

TEST(CliOptions, EverySharedOptionHasOneHelpTextAcrossTheCommands) {
    const SharedOption shared[] = {
        {"vehicle file (data/vehicles/<truck>/vehicle.json)", {"simulate", "modes", "calibrate", "diagnose", "run"}},
        {"measured dataset folder (test.json, average.csv, runs/)", {"calibrate", "diagnose", "run"}},
        {"measured dataset folder; only its test.json is used", {"simulate"}},
        {"override the vehicle file's excitation: contact (unilateral tyre contacts) or imposed (the road profile "
         "imposed on the tyres through bilateral springs, no lift-off)",
         {"simulate", "diagnose"}},
        {"; results do not depend on it", {"calibrate", "diagnose"}},
        {"continue a killed run in the same --out: finished evaluations are read from", {"calibrate", "diagnose"}},
    };
    for (const auto& option : shared)
        for (const auto& command : option.commands) {
            const std::string help = helpOf(command);
            ASSERT_FALSE(help.empty()) << command;
            EXPECT_NE(help.find(option.help), std::string::npos) << command << ": " << option.help << "\n" << help;
        }
}

TEST(CliOptions, OutputFoldersShowTheirDefault) {
    for (const char* command : {"simulate", "modes", "loads", "calibrate", "diagnose", "run"}) {
        const std::string help = helpOf(command);
        EXPECT_NE(help.find("--out TEXT=forkbench-out/" + std::string(command) + "\n"), std::string::npos) << help;
        EXPECT_NE(help.find(std::string(command) == "run" ? " run folder\n" : " output folder\n"), std::string::npos)
            << help;
    }
}

}  // namespace

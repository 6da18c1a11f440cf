#pragma once
/// Temp folders that belong to one test alone, so tests run in parallel (`ctest -j`) never
/// share one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <string>

namespace forkbench::testing_scratch {

/// <tmp>/forkbench_<tag>_<Suite>_<Test> while a test runs. In a suite's set-up no test runs
/// yet, and ctest starts every test of a suite in a process of its own, each with its own
/// set-up: there it is <tmp>/forkbench_<tag>_pid<pid>. The folder is not created.
inline std::string scratchDir(const std::string& tag) {
    std::string name = "forkbench_" + tag;
    if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info())
        name += std::string("_") + test->test_suite_name() + "_" + test->name();
    else
        name += "_pid" + std::to_string(getpid());
    // Parameterised tests have '/' in their names.
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    return (std::filesystem::temp_directory_path() / name).string();
}

/// scratchDir(tag), emptied of an earlier run's files; created when `create`.
inline std::filesystem::path freshScratchDir(const std::string& tag, bool create) {
    const std::filesystem::path dir = scratchDir(tag);
    std::filesystem::remove_all(dir);
    if (create) std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace forkbench::testing_scratch

// A diagnosis killed with SIGKILL once evaluations are in its history.csv files and resumed
// with --resume keeps every finished row whole, simulates none of them again and ends with
// the same files as a run that was never interrupted.
#include "common/json_input.h"
#include "tests/support/process.h"
#include "tests/support/result_files.h"
#include "tests/support/model_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

using namespace forkbench;
using namespace forkbench::testing_process;
namespace fs = std::filesystem;

namespace {

/// Every history.csv below `out` (baseline/, candidates/<id>/): relative path -> text.
std::map<std::string, std::string> histories(const std::string& out) {
    return filesBelow(out, [](const std::string& name) { return name == "history.csv"; });
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

/// Finished evaluations: the rows below the header of every history.csv.
std::size_t rowCount(const std::map<std::string, std::string>& files) {
    std::size_t rows = 0;
    for (const auto& f : files) rows += std::max<std::size_t>(lines(f.second).size(), 1) - 1;
    return rows;
}

/// Kills `diagnose --fast --max-evals maxEvals` once `killAfterRows` evaluations are in its
/// history files, resumes it on two threads, and compares with an uninterrupted run.
void expectKilledDiagnosisResumesLosingNothing(const std::string& dir, int maxEvals, std::size_t killAfterRows) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto args = [&](const std::string& out, const std::string& jobs) {
        return std::vector<std::string>{"diagnose", "--vehicle", synthetic::kBundledVehicle, "--test",
                                        synthetic::kBundledDataset, "--out", dir + "/" + out, "--fast",
                                        "--max-evals", std::to_string(maxEvals), "--jobs", jobs};
    };

    const pid_t pid = spawnForkbench(args("killed", "1"), dir + "/killed.out", dir + "/killed.err");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
    while (rowCount(histories(dir + "/killed")) < killAfterRows && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(pid, SIGKILL);
    EXPECT_EQ(waitExitCode(pid), 128 + SIGKILL) << "the run ended before it was killed";
    EXPECT_FALSE(fs::exists(dir + "/killed/diagnosis.json"));
    const auto before = histories(dir + "/killed");
    const std::size_t finished = rowCount(before);
    ASSERT_GE(finished, killAfterRows) << testing_files::readFileText(dir + "/killed.err");
    for (const auto& [file, text] : before)
        EXPECT_EQ(text.back(), '\n') << file << " ends in a torn row";

    std::vector<std::string> resumeArgs = args("killed", "2");
    resumeArgs.push_back("--resume");
    const Result resumed = runForkbench(resumeArgs, dir + "/resumed");
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    // Every simulation adds a row of its own (a point met again in the same run is answered
    // from the file too, so reused_from_history counts those as well): the resumed run
    // simulated only the rows that were not there.
    const nlohmann::json timing = readJsonFile(dir + "/killed/timing.json");
    const auto after = histories(dir + "/killed");
    EXPECT_EQ(timing.at("simulated").get<std::size_t>() + finished, rowCount(after));
    EXPECT_GE(timing.at("reused_from_history").get<std::size_t>(), finished);
    for (const auto& [file, text] : before) {
        ASSERT_TRUE(after.count(file)) << file;
        const std::vector<std::string> rows = lines(after.at(file));
        const std::set<std::string> kept(rows.begin(), rows.end());
        EXPECT_EQ(kept.size(), rows.size()) << file << ": an evaluation is in it twice";
        for (const std::string& row : lines(text)) EXPECT_TRUE(kept.count(row)) << file << ": lost row " << row;
    }

    const Result straight = runForkbench(args("straight", "1"), dir + "/straight");
    ASSERT_EQ(straight.code, 0) << straight.err;
    const nlohmann::json straightTiming = readJsonFile(dir + "/straight/timing.json");
    EXPECT_EQ(straightTiming.at("simulated").get<std::size_t>(), timing.at("simulated").get<std::size_t>() + finished);
    EXPECT_EQ(straightTiming.at("evaluations"), timing.at("evaluations"));
    const auto expected = resultFilesExceptTiming(dir + "/straight"), got = resultFilesExceptTiming(dir + "/killed");
    ASSERT_FALSE(expected.empty());
    for (const auto& [file, bytes] : expected) {
        ASSERT_TRUE(got.count(file)) << file << " is missing after the resume";
        EXPECT_TRUE(bytes == got.at(file)) << file << " differs from the uninterrupted run";
    }
    EXPECT_EQ(got.size(), expected.size());
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace

TEST(DiagnoseResume, KilledShortDiagnosisResumesLosingNoEvaluation) {
    // Two evaluations per model: killed inside the first candidate.
    expectKilledDiagnosisResumesLosingNothing(testing_scratch::scratchDir("diagnose_resume"), 2, 3);
}

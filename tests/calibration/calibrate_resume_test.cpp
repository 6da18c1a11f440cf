// Long: a calibration killed with SIGKILL and resumed with --resume repeats no finished
// evaluation and ends with the same files as an uninterrupted run, whatever --jobs.
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/support/process.h"
#include "tests/support/model_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

using namespace forkbench;
using namespace forkbench::testing_process;

namespace {

const char* const kSpec = R"({
  "parameters": [
    {"name": "contact.front.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "contact.front.obstacle.Cmax", "lower_factor": 0.25, "upper_factor": 4}
  ],
  "optimiser": {"max_evaluations": 9, "initial_step": 0.3, "stop_pk1_error_pct": 0}
})";

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

/// The parameter cells of each history row (everything after the fixed columns but the message).
std::vector<std::string> parameterKeys(const std::string& history) {
    std::vector<std::string> keys;
    const auto all = lines(history);
    for (std::size_t i = 1; i < all.size(); ++i) {
        std::vector<std::string> cells;
        std::stringstream row(all[i]);
        for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
        keys.push_back(cells.at(13) + "," + cells.at(14));
    }
    return keys;
}

}  // namespace

TEST(CalibrateResume, KilledRunResumesWithoutRepeatingAnEvaluationAndMatchesAnUninterruptedRun) {
    const std::string dir = testing_scratch::scratchDir("calibrate_resume");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    writeFileAtomically(dir + "/spec.json", kSpec);
    const VehicleSpec nominal = readVehicleSpec(synthetic::kBundledVehicle);
    VehicleSpec truth = nominal;
    truth.contacts.at("front").ground.stiffness_N_per_m_pow *= 1.4;
    truth.contacts.at("front").obstacle.damping_max_N_s_per_m *= 0.6;
    synthetic::writeModelDataset(dir + "/data", truth, 2.6);
    auto args = [&](const std::string& out, const std::string& jobs) {
        return std::vector<std::string>{"calibrate", "--vehicle", synthetic::kBundledVehicle, "--test", dir + "/data",
                                        "--spec", dir + "/spec.json", "--out", dir + "/" + out, "--jobs", jobs,
                                        // The published objective: history.csv answers its points on
                                        // resume (the record objective's residuals are simulated again).
                                        "--objective", "published"};
    };

    // Kill the first run once three evaluations are in history.csv.
    const pid_t pid = spawnForkbench(args("killed", "1"), dir + "/killed.out", dir + "/killed.err");
    const std::string history = dir + "/killed/history.csv";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(4);
    while (lines(testing_files::readFileText(history)).size() < 4 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(pid, SIGKILL);
    EXPECT_EQ(waitExitCode(pid), 128 + SIGKILL);
    EXPECT_FALSE(std::filesystem::exists(dir + "/killed/calibration.json"));
    const std::string beforeText = testing_files::readFileText(history);
    std::size_t finished = 0;
    for (char c : beforeText) finished += c == '\n';
    finished -= 1;  // the header
    ASSERT_GE(finished, 3u) << testing_files::readFileText(dir + "/killed.err");

    std::vector<std::string> resumeArgs = args("killed", "2");
    resumeArgs.push_back("--resume");
    const Result resumed = runForkbench(resumeArgs, dir + "/resumed");
    // Nine evaluations need not reach a point feasible on the whole record (exit 1, the
    // result in calibration.infeasible.json): what is under test is the resume.
    ASSERT_TRUE(resumed.code == 0 || resumed.code == 1) << resumed.err;
    const nlohmann::json timing = readJsonFile(dir + "/killed/timing.json");
    EXPECT_EQ(timing["reused_from_history"].get<std::size_t>(), finished);
    EXPECT_EQ(timing["simulated"].get<int>(), timing["evaluations"].get<int>() - static_cast<int>(finished));
    const std::vector<std::string> keys = parameterKeys(testing_files::readFileText(history));
    EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size()) << "an evaluation was repeated";
    EXPECT_EQ(static_cast<int>(keys.size()), timing["evaluations"].get<int>());

    // The same files as a run that was never interrupted, on one thread.
    const Result straight = runForkbench(args("straight", "1"), dir + "/straight");
    ASSERT_EQ(straight.code, resumed.code) << straight.err;
    const std::string result = resumed.code == 0 ? "/calibration.json" : "/calibration.infeasible.json";
    EXPECT_EQ(testing_files::readFileText(dir + "/straight" + result), testing_files::readFileText(dir + "/killed" + result));
    EXPECT_EQ(testing_files::readFileText(dir + "/straight/history.csv"), testing_files::readFileText(history));
    if (resumed.code == 0) {
        EXPECT_EQ(testing_files::readFileText(dir + "/straight/vehicle.calibrated.json"),
                  testing_files::readFileText(dir + "/killed/vehicle.calibrated.json"));
    }
    std::filesystem::remove_all(dir);
}

// The same inputs give byte-identical result files run after run: `simulate`, `loads` on its
// loads.csv and a short `calibrate`, each run twice into two folders. Wall-clock figures
// live only in timing.json, which is left out of the comparison.
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/support/process.h"
#include "tests/support/result_files.h"
#include "tests/support/model_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

using namespace forkbench;
using namespace forkbench::testing_process;
namespace fs = std::filesystem;

namespace {

void expectIdenticalResults(const std::string& first, const std::string& second) {
    for (const std::string& d : resultFileDifferences(first, second)) ADD_FAILURE() << d << " between the runs";
}

struct Determinism : testing::Test {
    std::string dir = testing_scratch::scratchDir("determinism");
    void SetUp() override {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir);
    }
    /// The bundled test.json with a 2.6 s record (both impacts and the pk windows).
    std::string shortTest() const {
        const std::string test = dir + "/test";
        fs::create_directories(test);
        nlohmann::json t = readJsonFile(synthetic::kBundledDataset + "/test.json");
        t["record_length_s"] = 2.6;
        t.erase("runs");
        writeJsonFile(test + "/test.json", t);
        return test;
    }
    /// Runs the command; returns its exit code (0, or `allowed` too).
    int run(const std::vector<std::string>& args, const std::string& name, int allowed = 0) {
        const Result r = runForkbench(args, dir + "/" + name);
        EXPECT_TRUE(r.code == 0 || r.code == allowed) << name << ": exit " << r.code << ": " << r.err;
        return r.code;
    }
};

}  // namespace

TEST_F(Determinism, SimulateAndLoadsTwiceGiveByteIdenticalFiles) {
    const std::string test = shortTest();
    for (const std::string run : {"a", "b"}) {
        this->run({"simulate", "--vehicle", synthetic::kBundledVehicle, "--test", test, "--out", dir + "/" + run + "/simulate"},
                  "simulate_" + run);
        this->run({"loads", "--input", dir + "/" + run + "/simulate/loads.csv", "--out", dir + "/" + run + "/loads"},
                  "loads_" + run);
    }
    expectIdenticalResults(dir + "/a", dir + "/b");
}

TEST_F(Determinism, ShortCalibrateTwiceGivesByteIdenticalFiles) {
    // Two unknowns against a dataset the model made with one of them off its nominal value,
    // three evaluations and the identifiability study each time.
    const std::string data = dir + "/data";
    VehicleSpec truth = readVehicleSpec(synthetic::kBundledVehicle);
    truth.contacts.at("front").ground.stiffness_N_per_m_pow *= 1.3;
    synthetic::writeModelDataset(data, truth, 2.6);
    writeFileAtomically(dir + "/spec.json", R"({"parameters": [
        {"name": "contact.front.ground.K", "lower_factor": 0.25, "upper_factor": 4},
        {"name": "contact.front.obstacle.Cmax", "lower_factor": 0.25, "upper_factor": 4}]})");
    // Three evaluations need not reach the published acceptance (exit 1, calibration.infeasible.json):
    // what is pinned here is that both runs write the same files with the same exit code.
    std::vector<int> codes;
    for (const std::string run : {"a", "b"})
        codes.push_back(this->run({"calibrate", "--vehicle", synthetic::kBundledVehicle, "--test", data, "--spec",
                                   dir + "/spec.json", "--out", dir + "/" + run, "--max-evals", "3", "--objective",
                                   "published"},
                                  "calibrate_" + run, 1));
    EXPECT_EQ(codes[0], codes[1]);
    expectIdenticalResults(dir + "/a", dir + "/b");
}

// Long: calibrations against data made by the model itself from known parameters.
#include "calibration/calibration_run.h"
#include "calibration/parameter_map.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/support/model_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

using namespace forkbench;

namespace {

/// Three identifiable unknowns: the ground stiffness of both axles and the front obstacle
/// damping that makes the impact spike. The measured pitch comes from the signal estimator,
/// the simulated one from the linearised mode: on this truck they differ by about 2 % for
/// the same parameters, so the optimiser's pitch tolerance here (4 %) keeps the truth
/// feasible; the acceptance stays the published 5 %.
const char* const kSpec = R"({
  "description": "recovery test",
  "parameters": [
    {"name": "contact.front.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "contact.rear.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "contact.front.obstacle.Cmax", "lower_factor": 0.25, "upper_factor": 4}
  ],
  "optimiser": {"max_evaluations": 80, "initial_step": 0.3, "x_tolerance": 0.003, "stop_pk1_error_pct": 0.5,
                 "pitch_constraint_tolerance_pct": 4}
})";

const std::map<std::string, double> kTruthFactor{
    {"contact.front.ground.K", 1.5}, {"contact.rear.ground.K", 1.3}, {"contact.front.obstacle.Cmax", 0.5}};

struct Recovery : testing::Test {
    static std::string dir;
    static void SetUpTestSuite() {
        dir = testing_scratch::scratchDir("calibration_recovery");
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        writeFileAtomically(dir + "/spec.json", kSpec);
        const VehicleSpec nominal = readVehicleSpec(synthetic::kBundledVehicle);
        const ParameterMap map(readCalibrationSpec(dir + "/spec.json"), nominal);
        std::vector<double> truth = map.initialPhysical();
        for (std::size_t j = 0; j < map.size(); ++j) truth[j] *= kTruthFactor.at(map.parameters()[j].name);
        synthetic::writeModelDataset(dir + "/data", map.apply(nominal, truth), 5.0);
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(dir); }

    nlohmann::json calibrate(const std::string& objective, const std::string& out) {
        CalibrationRunOptions o;
        o.vehicleFile = synthetic::kBundledVehicle;
        o.testFolder = dir + "/data";
        o.outFolder = dir + "/" + out;
        o.specFile = dir + "/spec.json";
        o.objective = objective;
        o.jobs = 2;
        const CalibrationRunSummary s = runCalibration(o);
        EXPECT_TRUE(s.feasible);
        return readJsonFile(o.outFolder + "/calibration.json");
    }
};
std::string Recovery::dir;

void expectTolerancesMet(const nlohmann::json& c) {
    EXPECT_TRUE(c["feasible"].get<bool>());
    for (const char* t : {"pk1", "pk2", "pitch_hz"}) EXPECT_TRUE(c["targets"][t]["pass"].get<bool>()) << t << c["targets"][t];
}

}  // namespace

TEST_F(Recovery, SignalObjectiveRecoversTheIdentifiableParameters) {
    const nlohmann::json c = calibrate("signal", "signal");
    expectTolerancesMet(c);
    int identifiable = 0;
    for (const auto& p : c["parameters"]) {
        const std::string name = p["name"];
        const double ratio = p["calibrated"].get<double>() / p["initial"].get<double>();
        if (!p["identifiable"].get<bool>()) continue;
        ++identifiable;
        // 10 %: the obstacle damping leaves its mark only in the short impact spike, and the
        // integrator's adaptive steps put a noise floor under the residual.
        EXPECT_NEAR(ratio / kTruthFactor.at(name), 1.0, 0.10) << name << " calibrated x" << ratio;
    }
    EXPECT_GE(identifiable, 2);
    EXPECT_LT(c["signal_residual"]["calibrated"].get<double>(), 0.05 * c["signal_residual"]["initial"].get<double>());
}

TEST_F(Recovery, PublishedObjectiveMeetsTheStudysTolerances) {
    const nlohmann::json c = calibrate("published", "published");
    expectTolerancesMet(c);
    EXPECT_LE(std::fabs(c["targets"]["pk1"]["error_pct"].get<double>()), 3.0);
    EXPECT_EQ(c["problem"]["unknowns"].get<int>(), 3);
    EXPECT_GT(c["targets"]["pk1"]["initial_error_pct"].get<double>(), 10.0);  // the start missed it
}

// Long: the record objective's calibration against data the model made itself, with
// run-to-run scatter (the synthetic generator: speed scatter, sensor noise, the rig's
// low-pass), so that the odd / even split and the intervals mean something.
//   Recovery: mass properties and contact terms perturbed together (pitch inertia x0.75,
//   the frame 0.1 m higher, front ground stiffness x1.4); every parameter the calibration
//   says the data fix lies within the interval it reports, and the held-out record is not
//   worse.
//   The same on the 3-wheel mevea-2t, whose tyres follow TMeasy (front ground stiffness a1
//   x1.4 through the law-following alias, pitch inertia x0.85, the counterweight 0.08 m higher).
//   Prediction: the calibrated vehicle, unchanged, at 8 and 14 km/h against data made by
//   the truth at those speeds: peaks within 5 % of the truth's and the held-out record
//   closer than the uncalibrated model's.
#include "calibration/calibration_run.h"
#include "calibration/parameter_map.h"
#include "calibration/record_objective.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_split.h"
#include "measurement/simulation.h"
#include "tests/scratch_dir.h"
#include "tests/support/synthetic_dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

using namespace forkbench;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";

const char* const kSpec = R"({
  "description": "record recovery test: mass properties and contact terms together",
  "parameters": [
    {"name": "contact.front.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "contact.rear.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "mass.chassis.Iyy_scale", "lower_factor": 0.5, "upper_factor": 1.5},
    {"name": "mass.chassis.frame.z", "lower_offset": -0.25, "upper_offset": 0.25}
  ]
})";

/// The truth: factors for the log parameters, offsets for the positions.
const std::map<std::string, double> kTruthFactor{
    {"contact.front.ground.K", 1.4}, {"contact.rear.ground.K", 1.0}, {"mass.chassis.Iyy_scale", 0.75}};
const std::map<std::string, double> kTruthOffset{{"mass.chassis.frame.z", 0.10}};

/// The truth: `nominal` with the spec's parameters moved by factors (log terms) and offsets
/// (positions).
VehicleSpec applyTruth(const std::string& specFile, const VehicleSpec& nominal, const std::map<std::string, double>& factor,
                       const std::map<std::string, double>& offset) {
    const ParameterMap map(readCalibrationSpec(specFile), nominal);
    std::vector<double> x = map.initialPhysical();
    for (std::size_t j = 0; j < map.size(); ++j) {
        const std::string& name = map.parameters()[j].name;
        if (factor.count(name)) x[j] *= factor.at(name);
        if (offset.count(name)) x[j] += offset.at(name);
    }
    return map.apply(nominal, x);
}

/// The bundled test at another speed, the front impact kept at the same record time.
TestDefinition atSpeed(const TestDefinition& t, double speed_kmh) {
    TestDefinition s = t;
    s.obstacle.x_position_m += t.front_impact_time_s * (speed_kmh - t.speed_kmh) / 3.6;
    s.speed_kmh = speed_kmh;
    s.name = t.name + "-" + std::to_string(static_cast<int>(speed_kmh)) + "kmh";
    return s;
}

struct RecordCalibration : testing::Test {
    static std::string dir;
    static VehicleSpec nominal, truth;
    static std::string dataset11;
    static nlohmann::json result;

    static SyntheticDatasetOptions options(std::uint64_t seed) {
        SyntheticDatasetOptions o;
        o.seed = seed;
        o.runs = 8;
        o.massPropertyScatter = 0.0;  // the mass properties are unknowns here: the truth is exact
        return o;
    }

    static void SetUpTestSuite() {
        dir = testing_scratch::scratchDir("record_calibration");
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        writeFileAtomically(dir + "/spec.json", kSpec);
        nominal = readVehicleSpec(kVehicle);
        truth = applyTruth(dir + "/spec.json", nominal, kTruthFactor, kTruthOffset);
        const TestDefinition bump = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
        dataset11 = makeSyntheticDataset(truth, bump, dir + "/data11", options(11)).folder;

        CalibrationRunOptions o;
        o.vehicleFile = kVehicle;
        o.testFolder = dataset11;
        o.outFolder = dir + "/calibrate";
        o.specFile = dir + "/spec.json";
        o.jobs = 2;
        runCalibration(o);
        result = readJsonFile(o.outFolder + "/calibration.json");
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(dir); }
};
std::string RecordCalibration::dir, RecordCalibration::dataset11;
VehicleSpec RecordCalibration::nominal, RecordCalibration::truth;
nlohmann::json RecordCalibration::result;

/// Every parameter the data fix lies within its interval; at least two are fixed; the
/// held-out record is not worse.
void expectRecovered(const nlohmann::json& result, const std::map<std::string, double>& factor,
                     const std::map<std::string, double>& offset) {
    ASSERT_EQ(result["objective"], "record");
    EXPECT_TRUE(result["converged"].get<bool>()) << result["solver"];
    int identified = 0;
    for (const auto& p : result["parameters"]) {
        const std::string name = p["name"];
        const double initial = p["initial"], calibrated = p["calibrated"];
        const double expected = factor.count(name) ? initial * factor.at(name) : initial + offset.at(name);
        if (!p["identifiable"].get<bool>()) continue;  // an unfixed parameter's interval is its bounds
        ++identified;
        const double lo = p["ci95"][0], hi = p["ci95"][1];
        EXPECT_LE(lo, expected) << name << " calibrated " << calibrated << " truth " << expected;
        EXPECT_GE(hi, expected) << name << " calibrated " << calibrated << " truth " << expected;
    }
    EXPECT_GE(identified, 2) << result["parameters"];
    EXPECT_FALSE(result["heldout_worse"].get<bool>()) << result["verdict"];
}

}  // namespace

TEST_F(RecordCalibration, RecoversMassPropertiesAndContactTermsWithinItsIntervals) {
    expectRecovered(result, kTruthFactor, kTruthOffset);
}

TEST(MeveaRecordCalibration, RecoversMassPropertiesAndContactTermsWithinItsIntervals) {
    const std::string dir = testing_scratch::scratchDir("record_calibration_mevea");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string vehicle = kData + "/vehicles/mevea-2t/vehicle.json";
    writeFileAtomically(dir + "/spec.json", R"({
      "parameters": [
        {"name": "contact.front.ground.stiffness", "lower_factor": 0.25, "upper_factor": 4},
        {"name": "contact.rear.ground.stiffness", "lower_factor": 0.25, "upper_factor": 4},
        {"name": "mass.chassis.Iyy_scale", "lower_factor": 0.5, "upper_factor": 1.5},
        {"name": "mass.chassis.counterweight.z", "lower_offset": -0.15, "upper_offset": 0.15}
      ]})");
    const std::map<std::string, double> factor{
        {"contact.front.ground.stiffness", 1.4}, {"contact.rear.ground.stiffness", 1.0}, {"mass.chassis.Iyy_scale", 0.85}};
    const std::map<std::string, double> offset{{"mass.chassis.counterweight.z", 0.08}};
    const VehicleSpec truth = applyTruth(dir + "/spec.json", readVehicleSpec(vehicle), factor, offset);
    SyntheticDatasetOptions o;
    o.seed = 21;
    o.runs = 8;
    o.massPropertyScatter = 0.0;
    const std::string data =
        makeSyntheticDataset(truth, readTestDefinition(kData + "/tests/mevea-2t-bump"), dir + "/data", o)
            .folder;
    CalibrationRunOptions run;
    run.vehicleFile = vehicle;
    run.testFolder = data;
    run.outFolder = dir + "/calibrate";
    run.specFile = dir + "/spec.json";
    run.jobs = 2;
    runCalibration(run);
    expectRecovered(readJsonFile(run.outFolder + "/calibration.json"), factor, offset);
    if (!testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

TEST_F(RecordCalibration, TheCalibratedModelPredictsOtherSpeeds) {
    const VehicleSpec calibrated = readVehicleSpec(dir + "/calibrate/vehicle.calibrated.json");
    const TestDefinition bump = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    for (const double speed : {8.0, 14.0}) {
        const std::string folder =
            makeSyntheticDataset(truth, atSpeed(bump, speed), dir + "/data" + std::to_string(int(speed)),
                                 options(100 + static_cast<std::uint64_t>(speed)))
                .folder;
        const MeasuredDataset data = readMeasuredDataset(folder);
        const FeatureWindows w = calcFeatureWindows(data.test, nominal.wheelbase_m(), data.test.record_length_s);
        const RunSplit split = splitRunsOddEven(data, w, "the prediction test");
        const RecordObjectiveSpec spec;
        const RecordTargets targets = makeRecordTargets(data, split, nominal.wheelbase_m(), spec);
        struct Prediction {
            RecordComparison heldout;
            double pk1 = 0, pk2 = 0;
        };
        auto predict = [&](const VehicleSpec& v) {
            const SimulationOutcome o = simulateBumpTest(v, data.test);
            return Prediction{compareRecord(targets, spec, o.run.channels, recordFeaturesOf(o), true),
                              o.pk1.value_mps2, o.pk2.value_mps2};
        };
        // The peaks against the truth's own (the averaged runs smear the sharp impact spike by
        // their speed scatter, which no model of one crossing reproduces); the record against
        // the held-out measured runs.
        const Prediction truthRun = predict(truth), before = predict(nominal), after = predict(calibrated);
        EXPECT_NEAR(after.pk1 / truthRun.pk1, 1.0, 0.05) << speed << " km/h";
        EXPECT_NEAR(after.pk2 / truthRun.pk2, 1.0, 0.05) << speed << " km/h";
        EXPECT_LT(after.heldout.relativeMeanSquare, before.heldout.relativeMeanSquare) << speed << " km/h";
    }
}

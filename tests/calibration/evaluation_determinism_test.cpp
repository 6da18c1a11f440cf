// One evaluation of the record objective gives the same residuals to the last bit, whatever
// the heap's layout and whichever thread runs it. ATLAS, which Debian's Ceres installs as the
// system's libblas / liblapack, sums in an order that depends on its arrays' addresses: at
// this point of a Levenberg-Marquardt path (step 277 of the bundled calibration), the run
// came out with 2839 or 2841 integrator steps depending on what had been allocated before,
// and the calibration went on along a different path (cmake/reference_lapack.cmake).
#include "calibration/calibration_spec.h"
#include "calibration/objective.h"
#include "calibration/record_objective.h"
#include "measurement/run_split.h"
#include "tests/support/model_dataset.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <thread>

using namespace forkbench;

namespace {

/// Live blocks of odd sizes, so that the next evaluation's arrays land at other addresses.
std::vector<std::unique_ptr<char[]>> shiftHeap(int count) {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int k = 0; k < count; ++k) blocks.emplace_back(new char[8 + 16 * k]);
    return blocks;
}

void expectIdentical(const Evaluation& a, const Evaluation& b, const std::string& what) {
    ASSERT_TRUE(a.ok && b.ok) << a.failure << b.failure;
    EXPECT_EQ(a.steps, b.steps) << what;
    EXPECT_EQ(a.objective, b.objective) << what;
    ASSERT_EQ(a.residuals.size(), b.residuals.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.residuals.size(); ++i) differing += a.residuals[i] != b.residuals[i];
    EXPECT_EQ(differing, 0u) << what << ": residuals that differ";
}

}  // namespace

TEST(EvaluationDeterminism, SameResidualsWhateverTheHeapLayoutAndThread) {
    const std::string vehicleFile = synthetic::kBundledVehicle;
    const VehicleSpec vehicle = readVehicleSpec(vehicleFile);
    const MeasuredDataset dataset = readMeasuredDataset(synthetic::kBundledDataset);
    CalibrationSpec spec = readDefaultRecordCalibrationSpec();
    appendVehicleUnknowns(spec, vehicleFile);
    const ParameterMap map(spec, vehicle);
    const MeasuredTargets measured = calcMeasuredTargets(dataset, vehicle.wheelbase_m());
    const RunSplit split = splitRunsOddEven(dataset, measured.windows, "the record objective");
    auto targets =
        std::make_shared<const RecordTargets>(makeRecordTargets(dataset, split, vehicle.wheelbase_m(), spec.record));
    CalibrationProblem problem(vehicle, dataset.test, measured, map, spec, ObjectiveKind::Record);
    problem.setRecordTargets(targets);

    const std::map<std::string, double> point = {
        {"contact.front.ground.stiffness", 6742245.269401527},
        {"contact.front.ground.damping", 4664.66779672002},
        {"contact.front.obstacle.stiffness", 4520139.358620337},
        {"contact.front.obstacle.damping", 3921.395927902791},
        {"contact.front.obstacle.dmax", 0.0047},
        {"contact.rear.ground.stiffness", 6005236.995240966},
        {"contact.rear.ground.damping", 2262.1242952685334},
        {"contact.rear.obstacle.stiffness", 4138060.012728343},
        {"contact.rear.obstacle.damping", 61997.321554066984},
        {"contact.rear.obstacle.dmax", 0.0021},
        {"hub.front.Ktz", 18444751.55196851},
        {"hub.front.Ctz", 2577505.50055666},
        {"hub.front.Ktx", 134920134.51424393},
        {"hub.rear.Ktz", 8763537.28924216},
        {"hub.rear.Ctz", 39506.19745056705},
        {"hub.rear.Ktx", 81762025.62046027},
        {"mass.chassis.Iyy_scale", 1.1684683059606278},
        {"mass.chassis.Ixx_scale", 1.0072430319823533},
        {"mass.chassis.counterweight.x", -2.7},
        {"mass.chassis.counterweight.z", 0.825922400227759},
        {"mass.chassis.frame.z", 0.95}};
    std::vector<double> physical;
    for (const std::string& name : map.names()) {
        ASSERT_TRUE(point.count(name)) << name << " is a new unknown of the default calibration: give it a value";
        physical.push_back(point.at(name));
    }
    ASSERT_EQ(physical.size(), point.size()) << "an unknown of the point left the default calibration";

    const Evaluation first = problem.evaluate(physical);
    for (int shift : {1, 2, 3, 5, 7}) {
        const auto blocks = shiftHeap(shift);
        expectIdentical(first, problem.evaluate(physical), "after " + std::to_string(shift) + " more live blocks");
    }
    Evaluation threaded;
    std::thread worker([&] { threaded = problem.evaluate(physical); });  // another malloc arena
    worker.join();
    expectIdentical(first, threaded, "on another thread");
}

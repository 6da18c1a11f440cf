// The diagnosis reads RPC III runs as it reads CSV ones: the bundled runs written as float32
// RPC III give the same data split, the same residuals of a model against both halves and
// the same effective sample count, within what float32 rounding of the inputs allows. (A
// whole diagnosis takes many minutes; every number its verdict reads is one of these.)
#include "diagnosis/diagnosis_data.h"
#include "diagnosis/diagnosis_settings.h"
#include "measurement/measured_dataset.h"
#include "measurement/simulation.h"
#include "tests/support/rpc3_dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

/// Relative agreement a few float32 roundings wide: the inputs carry 2^-24 relative error,
/// the filters and squares add a small multiple of it.
void expectClose(double a, double b, const std::string& what) {
    EXPECT_LE(std::abs(a - b), 1e-5 * std::max(std::abs(a), std::abs(b))) << what << ": " << a << " vs " << b;
}
}  // namespace

TEST(DiagnosisRpc3RoundTrip, ResidualsAndSampleCountsMatchTheCsvRuns) {
    const std::string csvFolder = kData + "/tests/traigo80-bump-11kmh";
    const MeasuredDataset csv = readMeasuredDataset(csvFolder);
    const MeasuredDataset rsp = readMeasuredDataset(testing_rpc3::copyWithRpc3Runs(csvFolder, csv.runs, "diag_rpc3"));
    const VehicleSpec vehicle = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    const DiagnosisSettings s;
    const DiagnosisData a = makeDiagnosisData(csv, vehicle.wheelbase_m(), s.fastRecord_s, s.windowEndAfterRear_s);
    const DiagnosisData b = makeDiagnosisData(rsp, vehicle.wheelbase_m(), s.fastRecord_s, s.windowEndAfterRear_s);
    ASSERT_EQ(a.channels, b.channels);
    ASSERT_EQ(a.begin, b.begin);
    ASSERT_EQ(a.end, b.end);
    ASSERT_EQ(a.fitRunCount, b.fitRunCount);
    SimulationOptions options;
    options.computeModes = false;
    const SimulationOutcome o = simulateBumpTest(vehicle, a.evalTest, options);
    const BandSplit model = modelBands(a, o.run.channels);
    expectClose(bandResidualMeanSquare(a, model, a.fitBands), bandResidualMeanSquare(b, model, b.fitBands), "fit");
    expectClose(bandResidualMeanSquare(a, model, a.heldoutBands), bandResidualMeanSquare(b, model, b.heldoutBands),
                "held out");
    ASSERT_EQ(a.heldoutRunBands.size(), b.heldoutRunBands.size());
    for (std::size_t r = 0; r < a.heldoutRunBands.size(); ++r)
        expectClose(bandResidualMeanSquare(a, model, a.heldoutRunBands[r]),
                    bandResidualMeanSquare(b, model, b.heldoutRunBands[r]), "held-out run " + std::to_string(r));
    expectClose(effectiveSampleCount(a, o.run.channels, a.heldoutAverage),
                effectiveSampleCount(b, o.run.channels, b.heldoutAverage), "effective samples");
}

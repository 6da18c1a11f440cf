// A diagnosis of the bundled runs written as float32 RPC III gives the verdict and the
// numbers of the CSV runs, within the float32 rounding of the inputs. Short fits (a few
// evaluations per model) keep it to minutes; the optimisers see inputs that differ by 2^-24
// relative, so they take the same steps and the results agree to a few roundings.
#include "common/json_input.h"
#include "measurement/measured_dataset.h"
#include "tests/support/process.h"
#include "tests/support/rpc3_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace forkbench;
using testing_process::runForkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

nlohmann::json diagnose(const std::string& dataset, const std::string& out) {
    const auto r = runForkbench({"diagnose", "--vehicle", kData + "/vehicles/traigo80/vehicle.json", "--test", dataset,
                                 "--out", out, "--fast", "--max-evals", "4", "--jobs", "2"},
                                out + "-cwd");
    EXPECT_EQ(r.code, 0) << r.err;
    return readJsonFile(out + "/diagnosis.json");
}

void expectClose(double a, double b, double relative, const std::string& what) {
    EXPECT_LE(std::abs(a - b), relative * std::max(std::abs(a), std::abs(b)) + 1e-9) << what << ": " << a << " vs " << b;
}
}  // namespace

TEST(DiagnoseRpc3RoundTrip, SameVerdictAndNumbersAsTheCsvRuns) {
    const std::string csvFolder = kData + "/tests/traigo80-bump-11kmh";
    const std::string dir = testing_scratch::freshScratchDir("diagnose_rpc3", true).string();
    const MeasuredDataset csv = readMeasuredDataset(csvFolder);
    const std::string rspFolder = testing_rpc3::copyWithRpc3Runs(csvFolder, csv.runs, "diagnose_rpc3_data");
    const nlohmann::json a = diagnose(csvFolder, dir + "/csv");
    const nlohmann::json b = diagnose(rspFolder, dir + "/rsp");
    EXPECT_EQ(a["verdict"]["cause"], b["verdict"]["cause"]);
    const double tolerance = 1e-4;  // a few float32 roundings through filters, fits and squares
    expectClose(a["baseline"]["heldout_residual_rms_mps2"], b["baseline"]["heldout_residual_rms_mps2"], tolerance,
                "base held out");
    expectClose(a["baseline"]["fit_residual_rms_mps2"], b["baseline"]["fit_residual_rms_mps2"], tolerance, "base fit");
    ASSERT_EQ(a["candidates"].size(), b["candidates"].size());
    for (std::size_t i = 0; i < a["candidates"].size(); ++i) {
        const auto& ca = a["candidates"][i];
        const auto& cb = b["candidates"][i];
        ASSERT_EQ(ca["id"], cb["id"]);
        const std::string id = ca["id"];
        expectClose(ca["heldout_residual_rms_mps2"], cb["heldout_residual_rms_mps2"], tolerance, id + " held out");
        EXPECT_EQ(ca["significant"], cb["significant"]) << id;
        EXPECT_EQ(ca["physical"], cb["physical"]) << id;
    }
}

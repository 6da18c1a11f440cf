// A diagnosis into an existing --out starts from none of an earlier run's results; a resumed
// one keeps the per-model histories it continues from (diagnosis/diagnosis_result.h).
#include "diagnosis/diagnosis_result.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {
fs::path earlierRun(const std::string& tag) {
    const fs::path dir = testing_scratch::freshScratchDir(tag, false);
    for (const char* folder : {"baseline", "candidates/chassis_flex", "controls/control_2"})
        fs::create_directories(dir / folder);
    for (const char* file : {"diagnosis.json", "vehicle.extended.json", "timing.json", "signature.csv",
                             "baseline/history.csv", "candidates/chassis_flex/history.csv",
                             "controls/control_2/history.csv", "notes.txt"})
        std::ofstream(dir / file) << "earlier\n";
    return dir;
}
}  // namespace

TEST(DiagnosisOutputFolder, ANewRunRemovesTheEarlierRunsModelsToo) {
    const fs::path dir = earlierRun("diag_rerun");
    removeDiagnosisResults(dir.string(), false);
    for (const char* gone : {"diagnosis.json", "vehicle.extended.json", "timing.json", "signature.csv", "baseline",
                             "candidates", "controls"})
        EXPECT_FALSE(fs::exists(dir / gone)) << gone;
    EXPECT_TRUE(fs::exists(dir / "notes.txt")) << "not a result";
}

TEST(DiagnosisOutputFolder, AResumedRunKeepsTheHistories) {
    const fs::path dir = earlierRun("diag_resume");
    removeDiagnosisResults(dir.string(), true);
    EXPECT_FALSE(fs::exists(dir / "diagnosis.json"));
    EXPECT_TRUE(fs::exists(dir / "candidates" / "chassis_flex" / "history.csv"));
    EXPECT_TRUE(fs::exists(dir / "baseline" / "history.csv"));
}

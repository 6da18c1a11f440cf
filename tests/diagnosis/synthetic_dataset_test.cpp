// The synthetic dataset generator writes a valid dataset in the data layout that reveals
// nothing of its truth, deterministically for a seed.
#include "measurement/measured_dataset.h"
#include "tests/support/file_text.h"
#include "tests/support/synthetic_dataset.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace forkbench;

namespace {
}  // namespace

TEST(SyntheticDataset, ValidLayoutNoHintDeterministic) {
    const std::string data = FORKBENCH_DATA_DIR;
    const VehicleSpec base = readVehicleSpec(data + "/vehicles/traigo80/vehicle.json");
    const TestDefinition tmpl = readTestDefinition(data + "/tests/traigo80-bump-11kmh");
    const auto parent = testing_scratch::scratchDir("synthetic");
    std::filesystem::remove_all(parent);
    SyntheticDatasetOptions o;
    o.seed = 7;
    o.hiddenExtension = "battery_rattle";
    o.runs = 3;
    o.record_length_s = 2.6;
    const SyntheticDataset a = makeSyntheticDataset(base, tmpl, parent, o);
    EXPECT_EQ(a.truth.id, "battery_rattle");
    const MeasuredDataset d = readMeasuredDataset(a.folder);
    EXPECT_EQ(d.runs.size(), 3u);
    EXPECT_EQ(d.average.sampleCount(), 5200u);
    const std::string everything = testing_files::readFileText(a.folder + "/test.json") + a.folder;
    EXPECT_EQ(everything.find("battery"), std::string::npos);
    EXPECT_EQ(everything.find("rattle"), std::string::npos);
    // Same seed, same bytes; the runs differ from each other (speed, noise).
    const std::string first = testing_files::readFileText(a.folder + "/average.csv");
    std::filesystem::remove_all(a.folder);
    const SyntheticDataset b = makeSyntheticDataset(base, tmpl, parent, o);
    EXPECT_EQ(testing_files::readFileText(b.folder + "/average.csv"), first);
    EXPECT_NE(testing_files::readFileText(b.folder + "/runs/run_01.csv"), testing_files::readFileText(b.folder + "/runs/run_02.csv"));
}

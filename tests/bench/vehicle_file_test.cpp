// The vehicle file's subsystem-file rule (bench/vehicle_file.h): which sections are file
// references, and the standalone document the calibration and the diagnosis write out.
#include "bench/vehicle_file.h"

#include "common/file_output.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace forkbench {
namespace {

namespace fs = std::filesystem;

TEST(VehicleFile, OnlyTheSubsystemSectionsAreFileReferences) {
    for (const char* key : {"bodies", "joints", "bushings", "wheel_stations", "sensors", "tyre_contacts"})
        EXPECT_TRUE(isSubsystemSection(key)) << key;
    for (const char* key : {"name", "description", "source", "excitation", "drive", "solver"})
        EXPECT_FALSE(isSubsystemSection(key)) << key;
}

TEST(VehicleFile, InliningKeepsStringValuesAndReadsSectionFiles) {
    const fs::path dir = testing_scratch::scratchDir("vehicle_file");
    fs::remove_all(dir);
    fs::create_directories(dir / "parts");
    const nlohmann::json bodies = nlohmann::json::array(
        {{{"name", "chassis"}, {"mesh", "meshes/frame.stl"}},
         {{"name", "mast"}, {"parts", nlohmann::json::array({{{"mesh", "meshes/upright.stl"}}})}}});
    writeJsonFile((dir / "parts" / "bodies.json").string(), bodies);
    writeJsonFile((dir / "vehicle.json").string(),
                  {{"name", "truck"}, {"excitation", "imposed"}, {"bodies", "parts/bodies.json"}});

    const nlohmann::json doc = readVehicleJsonInlined((dir / "vehicle.json").string());
    EXPECT_EQ(doc.at("name"), "truck");
    EXPECT_EQ(doc.at("excitation"), "imposed");  // a value, not a file called "imposed"
    ASSERT_TRUE(doc.at("bodies").is_array());
    ASSERT_EQ(doc.at("bodies").size(), 2u);
    // Meshes are relative to the file that names them (parts/), made absolute.
    const fs::path meshDir = fs::absolute(dir / "parts" / "meshes");
    EXPECT_EQ(doc["bodies"][0].at("mesh"), (meshDir / "frame.stl").lexically_normal().string());
    EXPECT_EQ(doc["bodies"][1]["parts"][0].at("mesh"), (meshDir / "upright.stl").lexically_normal().string());
    fs::remove_all(dir);
}

}  // namespace
}  // namespace forkbench

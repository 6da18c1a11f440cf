#include "common/bundled_data.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

/// <scratch>/install/data/vehicles/t/vehicle.json and <scratch>/cwd, the working directory.
struct FakeInstall {
    fs::path dir = testing_scratch::scratchDir("bundled"), root, cwd, saved = fs::current_path();

    FakeInstall() {
        fs::remove_all(dir);
        root = dir / "install";
        cwd = dir / "cwd";
        fs::create_directories(root / "data" / "vehicles" / "t");
        fs::create_directories(cwd);
        std::ofstream(root / "data" / "vehicles" / "t" / "vehicle.json") << "{}";
        fs::current_path(cwd);
    }
    ~FakeInstall() {
        fs::current_path(saved);
        fs::remove_all(dir);
    }
};

}  // namespace

TEST(BundledData, PathMissingInTheWorkingDirectoryIsFoundInTheInstall) {
    FakeInstall f;
    EXPECT_EQ(resolveBundledPath("data/vehicles/t/vehicle.json", f.root.string()),
              (f.root / "data/vehicles/t/vehicle.json").string());
    EXPECT_EQ(resolveBundledPath("data/vehicles/t", f.root.string()), (f.root / "data/vehicles/t").string());
}

TEST(BundledData, PathInTheWorkingDirectoryWins) {
    FakeInstall f;
    fs::create_directories(f.cwd / "data" / "vehicles" / "t");
    std::ofstream(f.cwd / "data" / "vehicles" / "t" / "vehicle.json") << "{}";
    EXPECT_EQ(resolveBundledPath("data/vehicles/t/vehicle.json", f.root.string()), "data/vehicles/t/vehicle.json");
}

TEST(BundledData, AbsoluteMissingOrUninstalledPathsStayAsGiven) {
    FakeInstall f;
    const std::string absolute = (f.cwd / "data/vehicles/t/vehicle.json").string();
    EXPECT_EQ(resolveBundledPath(absolute, f.root.string()), absolute);
    EXPECT_EQ(resolveBundledPath("data/vehicles/none/vehicle.json", f.root.string()), "data/vehicles/none/vehicle.json");
    EXPECT_EQ(resolveBundledPath("data/vehicles/t/vehicle.json", ""), "data/vehicles/t/vehicle.json");
}

TEST(BundledData, ABuildTreeHasNoInstalledData) {
    // The test executable lives in the build folder, which has no share/forkbench/data.
    EXPECT_EQ(installedDataRoot(), "");
}

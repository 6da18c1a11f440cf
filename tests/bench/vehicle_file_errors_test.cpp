// Bad vehicle files end with exit code 2 and a message naming file, field and value.
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

namespace {

const std::string kVehicleDir = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80";

struct Outcome {
    int exitCode;
    std::string output;
};

Outcome runModes(const std::string& vehicle) {
    const std::string cmd = std::string(FORKBENCH_EXECUTABLE) + " modes --vehicle " + vehicle + " --out " +
                            forkbench::testing_scratch::scratchDir("bad_vehicle_out") + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    char buf[512];
    while (fgets(buf, sizeof buf, pipe)) out += buf;
    const int status = pclose(pipe);
    return {WEXITSTATUS(status), out};
}

/// A copy of the bundled vehicle folder (subsystem files, meshes) with one edit.
std::string writeEdited(const std::string& name, const std::function<void(nlohmann::json&, nlohmann::json&)>& edit) {
    const auto dir = std::filesystem::path(forkbench::testing_scratch::scratchDir("bad_" + name));
    std::filesystem::remove_all(dir);
    std::filesystem::copy(kVehicleDir, dir, std::filesystem::copy_options::recursive);
    nlohmann::json vehicle = nlohmann::json::parse(std::ifstream(kVehicleDir + "/vehicle.json"));
    nlohmann::json bodies = nlohmann::json::parse(std::ifstream(kVehicleDir + "/bodies.json"));
    edit(vehicle, bodies);
    std::ofstream(dir / "vehicle.json") << vehicle.dump(2);
    std::ofstream(dir / "bodies.json") << bodies.dump(2);
    return (dir / "vehicle.json").string();
}

}  // namespace

TEST(VehicleFileErrors, MissingField) {
    const auto path = writeEdited("missing", [](nlohmann::json& v, nlohmann::json&) { v["bushings"][0].erase("child"); });
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("vehicle.json"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("bushings[0].child"), std::string::npos) << o.output;
}

TEST(VehicleFileErrors, NegativeMassInSubsystemFile) {
    const auto path = writeEdited("negative", [](nlohmann::json&, nlohmann::json& b) { b[1]["parts"][0]["mass_kg"] = -1450; });
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("bodies.json"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("mass_kg"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("-1450"), std::string::npos) << o.output;
}

TEST(VehicleFileErrors, InertiaNotPositiveDefinite) {
    const auto path = writeEdited("inertia", [](nlohmann::json&, nlohmann::json& b) {
        b[1].erase("parts");
        b[1]["mass_kg"] = 1450;
        b[1]["com_m"] = {0.45, 0, 1.5};
        b[1]["inertia_kgm2"] = {700, -20, 600};
    });
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("inertia_kgm2"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("not positive definite"), std::string::npos) << o.output;
}

TEST(VehicleFileErrors, UnknownKeyIsATypo) {
    const auto path = writeEdited("unknown", [](nlohmann::json& v, nlohmann::json&) {
        v["tyre_contacts"]["front"]["ground"]["stifness_N_per_m_pow"] = 1.0;
    });
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("tyre_contacts.front.ground.stifness_N_per_m_pow"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("unknown field"), std::string::npos) << o.output;
}

TEST(VehicleFileErrors, UnknownKeyInSubsystemFileNamesThatFile) {
    const auto path = writeEdited("unknown_sub", [](nlohmann::json&, nlohmann::json& b) { b[1]["parts"][0]["centre_m"] = {0, 0, 0}; });
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("bodies.json: bodies[1].parts[0].centre_m: unknown field"), std::string::npos) << o.output;
}

TEST(VehicleFileErrors, NumberTooLargeForADoubleIsOutOfRange) {
    // JSON has no inf; 1e999 would overflow to it.
    const auto path = writeEdited("infinite", [](nlohmann::json&, nlohmann::json& b) { b[1]["parts"][0]["mass_kg"] = 1450.25; });
    std::ifstream in(std::filesystem::path(path).parent_path() / "bodies.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("1450.25"), 7, "1e999");
    std::ofstream(std::filesystem::path(path).parent_path() / "bodies.json") << text;
    const Outcome o = runModes(path);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("bodies.json: a number is out of range"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("1e999"), std::string::npos) << o.output;
}

// Obstacle geometry from data: a measured section ("profile") or the section of a CAD mesh
// ("mesh"), against the analytic trapezoid of the same obstacle, down to the bump run.
#include "bench/obstacle_section.h"
#include "measurement/simulation.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <fstream>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

ObstacleDefinition trapezoid() {
    ObstacleDefinition o;
    o.height_m = 0.033;
    o.top_width_m = 0.20;
    o.ramp_width_m = 0.10;
    o.x_position_m = 2.0;
    return o;
}

/// The trapezoid as a closed prism 0.8 m wide, outward normals, ASCII STL in millimetres.
std::string writePrismStl(const ObstacleDefinition& t, const std::string& name) {
    const double r = t.ramp_width_m * 1e3, w = t.top_width_m * 1e3, h = t.height_m * 1e3, half = 400;
    const std::array<std::array<double, 2>, 4> p = {{{0, 0}, {r, h}, {r + w, h}, {2 * r + w, 0}}};
    using V = std::array<double, 3>;
    auto at = [&](int i, double y) { return V{p[i][0], y, p[i][1]}; };
    std::vector<std::array<V, 3>> facets = {{at(0, half), at(1, half), at(2, half)},
                                            {at(0, half), at(2, half), at(3, half)},
                                            {at(0, -half), at(2, -half), at(1, -half)},
                                            {at(0, -half), at(3, -half), at(2, -half)}};
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        facets.push_back({at(i, -half), at(j, half), at(i, half)});
        facets.push_back({at(i, -half), at(j, -half), at(j, half)});
    }
    const std::string path = testing::TempDir() + "/forkbench_obstacle_" + name + ".stl";
    std::ofstream out(path);
    out << "solid obstacle\n";
    for (const auto& f : facets) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (const V& v : f) out << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid obstacle\n";
    return path;
}

void expectSameSurface(const ObstacleProfile& a, const ObstacleProfile& b) {
    for (double x = -0.1; x < 0.6; x += 0.001) EXPECT_NEAR(a.heightAt(x), b.heightAt(x), 1e-9) << "x " << x;
}
}  // namespace

TEST(ObstacleSection, MeshInMillimetresCutsToTheTrapezoid) {
    const ObstacleDefinition t = trapezoid();
    ObstacleDefinition m = t;
    m.shape = ObstacleShape::Mesh;
    m.mesh_file = writePrismStl(t, "prism");
    m.mesh_unit = "mm";
    const ObstacleProfile fromMesh = makeObstacleProfile(m, 0.0);
    const ObstacleProfile exact = ObstacleProfile::trapezoid(t, 0.0);
    ASSERT_EQ(fromMesh.vertices().size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(fromMesh.vertices()[i].x, exact.vertices()[i].x, 1e-9) << i;
        EXPECT_NEAR(fromMesh.vertices()[i].z, exact.vertices()[i].z, 1e-9) << i;
    }
    // The same mesh read as metres is 1000 times too tall: the declared height catches it.
    m.mesh_unit = "m";
    try {
        makeObstacleProfile(m, 0.0);
        ADD_FAILURE() << "a unit mismatch went unnoticed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mesh_unit"), std::string::npos) << e.what();
    }
}

TEST(ObstacleSection, MeasuredProfileIsThePolylineThroughItsPoints) {
    ObstacleDefinition p;
    p.shape = ObstacleShape::Profile;
    p.section_x_m = {0.0, 0.1, 0.3, 0.4};
    p.section_z_m = {0.0, 0.033, 0.033, 0.0};
    p.height_m = 0.033;
    expectSameSurface(makeObstacleProfile(p, 1.5), ObstacleProfile::trapezoid(trapezoid(), 1.5));
}

TEST(ObstacleSection, BadSectionsNameThePoint) {
    auto message = [](std::vector<double> x, std::vector<double> z) {
        try {
            checkObstacleSection(x, z, "test.json: obstacle.section");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message({0, 0.2, 0.1, 0.4}, {0, 0.03, 0.03, 0}).find("point 2"), std::string::npos);
    EXPECT_NE(message({0, 0.1, 0.2, 0.4}, {0, 0.03, -0.01, 0}).find("below the ground"), std::string::npos);
    EXPECT_NE(message({0, 0.1, 0.4}, {0, 0.03, 0.01}).find("ends on the ground"), std::string::npos);
    EXPECT_NE(message({0.05, 0.1, 0.4}, {0, 0.03, 0}).find("leading bottom edge"), std::string::npos);
    EXPECT_NE(message({0, 0.1, 0.4}, {0, 0.03}).find("one z per x"), std::string::npos);
    EXPECT_EQ(message({0, 0.1, 0.3, 0.4}, {0, 0.033, 0.033, 0}), "");
}

// A test.json with the bundled test's trapezoid given as a measured section: the bump run
// over it is the run over the trapezoid.
TEST(ObstacleSection, BumpRunOverTheProfileMatchesTheTrapezoid) {
    const std::string src = kData + "/tests/traigo80-bump-11kmh";
    const std::filesystem::path dir = testing::TempDir() + "/forkbench_obstacle_profile_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    nlohmann::json j = nlohmann::json::parse(std::ifstream(src + "/test.json"));
    const double r = j["obstacle"]["ramp_width_m"], w = j["obstacle"]["top_width_m"], h = j["obstacle"]["height_m"];
    j["obstacle"] = {{"shape", "profile"},
                     {"section", {{"x_m", {0.0, r, r + w, 2 * r + w}}, {"z_m", {0.0, h, h, 0.0}}}},
                     {"x_position_m", j["obstacle"]["x_position_m"]}};
    std::ofstream(dir / "test.json") << j.dump(1);
    TestDefinition profile = readTestDefinition(dir.string());
    TestDefinition exact = readTestDefinition(src);
    EXPECT_EQ(profile.obstacle.shape, ObstacleShape::Profile);
    EXPECT_DOUBLE_EQ(profile.obstacle.height_m, h);
    for (TestDefinition* t : {&profile, &exact}) t->record_length_s = 2.6;  // front impact, flight, landing and rear impact
    const VehicleSpec v = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    SimulationOptions options;
    options.computeModes = false;
    const SimulationOutcome a = simulateBumpTest(v, profile, options), b = simulateBumpTest(v, exact, options);
    EXPECT_NEAR(a.pk1.value_mps2, b.pk1.value_mps2, 1e-9 * b.pk1.value_mps2);
    EXPECT_DOUBLE_EQ(a.pk1.time_s, b.pk1.time_s);
}

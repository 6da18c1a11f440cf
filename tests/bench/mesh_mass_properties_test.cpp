// Mesh mass properties against closed forms: meshes are written by the test as ASCII STL
// or OBJ and read back through assimp, as a user's CAD export would be.
#include "bench/mesh_mass_properties.h"
#include "bench/vehicle_spec.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

using Tri = std::array<Vec3d, 3>;

fs::path testDir() {
    const fs::path d = fs::temp_directory_path() /
                       ("forkbench_mesh_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(d);
    return d;
}

/// Outward-oriented triangles of an axis-aligned box centred at the origin.
std::vector<Tri> boxTriangles(double a, double b, double c) {
    const double x = a / 2, y = b / 2, z = c / 2;
    const Vec3d p[8] = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                        {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
    const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    std::vector<Tri> out;
    for (const auto& t : f) out.push_back({p[t[0]], p[t[1]], p[t[2]]});
    return out;
}

/// A prism over the regular n-gon of circumradius r, axis z, centred at the origin.
std::vector<Tri> prismTriangles(int n, double r, double h) {
    std::vector<Tri> out;
    const double pi = std::acos(-1.0);
    auto rim = [&](int k) {  // one value per vertex, so neighbouring facets share it exactly
        const double t = 2 * pi * (k % n) / n;
        return Vec3d{r * std::cos(t), r * std::sin(t), -h / 2};
    };
    for (int k = 0; k < n; ++k) {
        const Vec3d b0 = rim(k), b1 = rim(k + 1);
        const Vec3d u0{b0[0], b0[1], h / 2}, u1{b1[0], b1[1], h / 2};
        out.push_back({Vec3d{0, 0, -h / 2}, b1, b0});
        out.push_back({Vec3d{0, 0, h / 2}, u0, u1});
        out.push_back({b0, b1, u1});
        out.push_back({b0, u1, u0});
    }
    return out;
}

std::vector<Tri> transformed(std::vector<Tri> tris, const Mat3d& R, const Vec3d& t, double scale = 1.0) {
    for (auto& tri : tris)
        for (auto& p : tri) {
            Vec3d q{0, 0, 0};
            for (int i = 0; i < 3; ++i) q[i] = scale * (R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2] + t[i]);
            p = q;
        }
    return tris;
}

std::string writeStl(const fs::path& file, const std::vector<Tri>& tris) {
    std::ofstream out(file);
    out.precision(17);
    out << "solid test\n";
    for (const auto& t : tris) {
        out << "facet normal 0 0 0\n outer loop\n";
        for (const auto& p : t) out << "  vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << " endloop\nendfacet\n";
    }
    out << "endsolid test\n";
    return file.string();
}

std::string writeObj(const fs::path& file, const std::vector<Tri>& tris) {
    std::ofstream out(file);
    out.precision(17);
    for (const auto& t : tris)
        for (const auto& p : t) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (std::size_t i = 0; i < tris.size(); ++i) out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
    return file.string();
}

Mat3d rotation() {  // R = Rz(0.7) Ry(-0.4) Rx(1.1)
    const double a = 0.7, b = -0.4, c = 1.1;
    const Mat3d z{{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}};
    const Mat3d y{{{std::cos(b), 0, std::sin(b)}, {0, 1, 0}, {-std::sin(b), 0, std::cos(b)}}};
    const Mat3d x{{{1, 0, 0}, {0, std::cos(c), -std::sin(c)}, {0, std::sin(c), std::cos(c)}}};
    auto mul = [](const Mat3d& p, const Mat3d& q) {
        Mat3d r{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) r[i][j] += p[i][k] * q[k][j];
        return r;
    };
    return mul(z, mul(y, x));
}

void expectRelNear(double actual, double expected, double scale, double rel, const std::string& what) {
    EXPECT_NEAR(actual, expected, rel * scale) << what;
}

void expectInertiaNear(const Mat3d& actual, const Mat3d& expected, double rel) {
    double scale = 0;
    for (int i = 0; i < 3; ++i) scale = std::max(scale, std::abs(expected[i][i]));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            expectRelNear(actual[i][j], expected[i][j], scale, rel, "I[" + std::to_string(i) + "][" + std::to_string(j) + "]");
}

Mat3d boxInertia(double m, double a, double b, double c) {
    return {{{m * (b * b + c * c) / 12, 0, 0}, {0, m * (a * a + c * c) / 12, 0}, {0, 0, m * (a * a + b * b) / 12}}};
}

}  // namespace

TEST(MeshMassProperties, BoxStlMatchesClosedFormWithDensity) {
    const std::string f = writeStl(testDir() / "box.stl", boxTriangles(0.6, 0.4, 0.2));
    const TriangleMesh mesh = readTriangleMesh(f, 1.0);
    EXPECT_EQ(mesh.vertices_m.size(), 8u);  // STL repeats vertices per facet: merged
    const MeshMassProperties mp = calcMeshMassProperties(mesh, std::nullopt, 7850.0, f);
    const double v = 0.6 * 0.4 * 0.2, m = 7850 * v;
    EXPECT_NEAR(mp.volume_m3, v, 1e-6 * v);
    EXPECT_NEAR(mp.mass.mass_kg, m, 1e-6 * m);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(mp.mass.com_m[i], 0.0, 1e-12);
    expectInertiaNear(mp.mass.inertia_kgm2, boxInertia(m, 0.6, 0.4, 0.2), 1e-6);
}

TEST(MeshMassProperties, ShiftedRotatedBoxMatchesRotatedClosedForm) {
    const Mat3d R = rotation();
    const Vec3d t{1.5, -2.0, 0.75};
    const std::string f = writeObj(testDir() / "box.obj", transformed(boxTriangles(0.9, 0.5, 0.3), R, t));
    const MeshMassProperties mp = calcMeshMassProperties(readTriangleMesh(f, 1.0), 120.0, std::nullopt, f);
    EXPECT_NEAR(mp.volume_m3, 0.9 * 0.5 * 0.3, 1e-6 * 0.135);
    EXPECT_DOUBLE_EQ(mp.mass.mass_kg, 120.0);
    // assimp holds coordinates in single precision: 1e-6 relative to the offset.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(mp.mass.com_m[i], t[i], 1e-6 * 2.0);
    // I = R I_body R^T
    const Mat3d Ib = boxInertia(120.0, 0.9, 0.5, 0.3);
    Mat3d expected{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) expected[i][j] += R[i][k] * Ib[k][k] * R[j][k];
    EXPECT_GT(std::abs(expected[0][1]), 0.5);  // the rotation really couples the axes
    expectInertiaNear(mp.mass.inertia_kgm2, expected, 1e-6);
}

TEST(MeshMassProperties, FineCylinderIsTheTessellatedPrismExactlyAndTheCylinderWithinItsError) {
    // The mesh IS a prism over a regular 256-gon: its exact properties have a closed form
    // (polygon of circumradius r: area n r^2 sin(t)/2, polar moment per area r^2 (2 + cos t)/6,
    // t = 2 pi / n). The analytic cylinder differs by the tessellation error only.
    const int n = 256;
    const double r = 0.2, h = 0.5, rho = 1150, pi = std::acos(-1.0), th = 2 * pi / n;
    const std::string f = writeStl(testDir() / "cylinder.stl", prismTriangles(n, r, h));
    const MeshMassProperties mp = calcMeshMassProperties(readTriangleMesh(f, 1.0), std::nullopt, rho, f);
    const double area = n * r * r * std::sin(th) / 2, v = area * h, m = rho * v;
    const double polar = r * r * (2 + std::cos(th)) / 6;  // per unit mass
    EXPECT_NEAR(mp.volume_m3, v, 1e-6 * v);
    const Mat3d exact{{{m * (polar / 2 + h * h / 12), 0, 0}, {0, m * (polar / 2 + h * h / 12), 0}, {0, 0, m * polar}}};
    expectInertiaNear(mp.mass.inertia_kgm2, exact, 1e-6);
    // Against the true cylinder: the relative volume error is 1 - sin(t)/t (about 1e-4 here).
    const double vCyl = pi * r * r * h, tess = 1 - std::sin(th) / th;
    EXPECT_NEAR(mp.volume_m3 / vCyl - 1, -tess, 1e-6);
    const double izzCyl = 0.5 * rho * vCyl * r * r;
    EXPECT_LT(std::abs(mp.mass.inertia_kgm2[2][2] / izzCyl - 1), 3 * tess);
    EXPECT_GT(std::abs(mp.mass.inertia_kgm2[2][2] / izzCyl - 1), 1e-6);  // the tessellation error is real
}

TEST(MeshMassProperties, MillimetreMeshWithDeclaredUnitEqualsMetreMesh) {
    const Mat3d I3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const Vec3d t{0.3, 0.1, -0.2};
    const std::string fm = writeStl(testDir() / "m.stl", transformed(boxTriangles(0.6, 0.4, 0.2), I3, t));
    const std::string fmm = writeStl(testDir() / "mm.stl", transformed(boxTriangles(0.6, 0.4, 0.2), I3, t, 1000.0));
    const MeshMassProperties a = calcMeshMassProperties(readTriangleMesh(fm, 1.0), 50.0, std::nullopt, fm);
    const MeshMassProperties b =
        calcMeshMassProperties(readTriangleMesh(fmm, getMeshUnitScale("mm")), 50.0, std::nullopt, fmm);
    EXPECT_NEAR(b.volume_m3, 0.048, 1e-6 * 0.048);
    EXPECT_NEAR(b.density_kg_per_m3, a.density_kg_per_m3, 1e-6 * a.density_kg_per_m3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.mass.com_m[i], t[i], 1e-6 * 0.3);
    expectInertiaNear(b.mass.inertia_kgm2, a.mass.inertia_kgm2, 1e-6);
    // Read as metres, the same file is a billion times the volume: the unit matters.
    const MeshMassProperties wrong = calcMeshMassProperties(readTriangleMesh(fmm, 1.0), 50.0, std::nullopt, fmm);
    EXPECT_NEAR(wrong.volume_m3 / b.volume_m3, 1e9, 1e3);
    EXPECT_THROW(getMeshUnitScale("inch"), InputError);
}

TEST(MeshMassProperties, OpenMeshIsRejectedWithItsBoundaryEdges) {
    std::vector<Tri> tris = boxTriangles(1, 1, 1);
    tris.pop_back();  // one triangle missing: its three edges are boundary edges
    const std::string f = writeStl(testDir() / "open.stl", tris);
    try {
        readTriangleMesh(f, 1.0);
        FAIL() << "an open mesh was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("open mesh: 3 boundary edges"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("open.stl"), std::string::npos) << e.what();
    }
}

TEST(MeshMassProperties, FlippedFaceIsRejectedAsInconsistentOrientation) {
    std::vector<Tri> tris = boxTriangles(1, 1, 1);
    std::swap(tris[4][1], tris[4][2]);
    const std::string f = writeObj(testDir() / "flipped.obj", tris);
    try {
        readTriangleMesh(f, 1.0);
        FAIL() << "a mesh with a flipped face was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("inconsistent orientation"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("flipped.obj"), std::string::npos) << e.what();
    }
}

TEST(MeshMassProperties, InwardFacingMeshGivesTheSameSolid) {
    std::vector<Tri> tris = boxTriangles(0.6, 0.4, 0.2);
    for (auto& t : tris) std::swap(t[1], t[2]);
    const std::string f = writeStl(testDir() / "inward.stl", tris);
    const MeshMassProperties mp = calcMeshMassProperties(readTriangleMesh(f, 1.0), 10.0, std::nullopt, f);
    EXPECT_NEAR(mp.volume_m3, 0.048, 1e-6 * 0.048);
    expectInertiaNear(mp.mass.inertia_kgm2, boxInertia(10.0, 0.6, 0.4, 0.2), 1e-6);
}

TEST(MeshMassProperties, MassAndDensityAreExclusive) {
    const std::string f = writeStl(testDir() / "box.stl", boxTriangles(1, 1, 1));
    const TriangleMesh mesh = readTriangleMesh(f, 1.0);
    EXPECT_THROW(calcMeshMassProperties(mesh, 1.0, 1.0, f), InputError);
    EXPECT_THROW(calcMeshMassProperties(mesh, std::nullopt, std::nullopt, f), InputError);
    EXPECT_THROW(calcMeshMassProperties(mesh, -1.0, std::nullopt, f), InputError);
}

TEST(MeshMassProperties, Traigo80BatteryMeshInMillimetresGivesTheWeighedBox) {
    // data/vehicles/traigo80/meshes/battery.obj: the 1200 x 1050 x 850 mm battery envelope
    // in mm, placed by mesh_position_m and scaled to the weighed 2,824 kg.
    const VehicleSpec spec = readVehicleSpec(std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json");
    const BodySpec& b = spec.body("battery");
    ASSERT_EQ(b.parts.size(), 1u);
    EXPECT_EQ(b.parts[0].shape, PartShape::Mesh);
    EXPECT_DOUBLE_EQ(b.mass.mass_kg, 2824.0);
    EXPECT_NEAR(b.mass.com_m[0], -1.0, 1e-9);
    EXPECT_NEAR(b.mass.com_m[1], 0.0, 1e-9);
    EXPECT_NEAR(b.mass.com_m[2], 0.8, 1e-9);
    expectInertiaNear(b.mass.inertia_kgm2, boxInertia(2824.0, 1.2, 1.05, 0.85), 1e-6);
}

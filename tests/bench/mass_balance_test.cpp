// The mass balance holds the weighed total and COM x by solving two part masses, and the
// inertia scales stretch a body's mass distribution. Expected values are hand calculations
// from the bodies' figures (data/vehicles/traigo80/README.md), not program output.
#include "bench/mass_balance.h"

#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "common/json_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace forkbench;

namespace {

const std::string kTraigo = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

const SolidPart& part(const VehicleSpec& v, const std::string& body, const std::string& name) {
    for (const auto& p : v.body(body).parts)
        if (p.name == name) return p;
    throw std::runtime_error("no part " + name);
}
SolidPart& updPart(VehicleSpec& v, const std::string& body, const std::string& name) {
    return const_cast<SolidPart&>(part(v, body, name));
}

double firstMomentX(const VehicleSpec& v) {
    double q = 0;
    for (const auto& b : v.bodies) q += b.mass.mass_kg * b.mass.com_m[0];
    return q;
}

/// The Traigo 80 vehicle file with its mass_balance section replaced (the subsystem files
/// are still found beside the real file).
std::string errorWithBalance(const std::string& balance) {
    std::ifstream in(kTraigo);
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json doc = nlohmann::json::parse(text.str());
    doc["mass_balance"] = nlohmann::json::parse(balance);
    try {
        readVehicleSpecText(doc.dump(), kTraigo);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// The Traigo 80 with every subsystem inlined and its chassis edited by `edit`: the error
/// of reading it, or "" (the file is named as the real one).
template <class Edit>
std::string errorWithChassis(Edit edit) {
    nlohmann::json doc = readVehicleJsonInlined(kTraigo);
    edit(doc["bodies"][0]);
    try {
        readVehicleSpecText(doc.dump(), kTraigo);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

// README "Solved from the weights": the parts other than frame and counterweight weigh
// 8,337 kg with a first moment of -3,532.15 kg m about the front axle (mast 652.5, carriage
// 396, forks 770.8, battery -2,824, cabin -521.85, operator -92, rear hubs -322, rear wheels
// -717.6, rear axle -874). The weighed rear share puts the COM at -2.3 x 7,925 / 17,280 m:
//   m_f + m_cw = 8,943;  -0.7 m_f - 2.8 m_cw = -18,227.5 + 3,532.15 = -14,695.35
//   -> m_cw = (14,695.35 - 0.7 x 8,943) / 2.1 = 4,016.786 kg, m_f = 4,926.214 kg.
TEST(MassBalance, ReproducesTheHandSolveOfTheTraigo80) {
    const VehicleSpec v = readVehicleSpec(kTraigo);
    ASSERT_TRUE(v.mass_balance.has_value());
    EXPECT_NEAR(part(v, "chassis", "frame").mass_kg, 4926.2, 0.05);
    EXPECT_NEAR(part(v, "chassis", "counterweight").mass_kg, 4016.8, 0.05);
    EXPECT_NEAR(part(v, "chassis", "counterweight").mass_kg, 8435.25 / 2.1, 1e-9);
    EXPECT_NEAR(v.totalMass_kg(), 17280.0, 1e-9);
    EXPECT_NEAR(firstMomentX(v) / 17280.0, -2.3 * 7925.0 / 17280.0, 1e-12);
    EXPECT_NEAR(heldComX_m(v), -2.3 * 7925.0 / 17280.0, 1e-15);
}

// The counterweight (a mesh) 0.1 m forward, at x = -2.7: the same two equations give
//   m_cw = (14,695.35 - 0.7 x 8,943) / 2.0 = 4,217.625 kg, m_f = 4,725.375 kg,
// and by hand -0.7 x 4,725.375 - 2.7 x 4,217.625 = -3,307.7625 - 11,387.5875 = -14,695.35.
// The mesh's inertia follows its mass: box envelope 0.70 x 1.90 x 1.10 m, Iyy = m (0.7^2 +
// 1.1^2) / 12 (to the mesh file's single-precision vertices).
TEST(MassBalance, MovingTheCounterweightResolvesTheMassesToHoldTheLoads) {
    VehicleSpec v = readVehicleSpec(kTraigo);
    updPart(v, "chassis", "counterweight").center_m[0] = -2.7;
    updateMassProperties(v);
    const SolidPart& cw = part(v, "chassis", "counterweight");
    EXPECT_NEAR(cw.mass_kg, 4217.625, 1e-9);
    EXPECT_NEAR(part(v, "chassis", "frame").mass_kg, 4725.375, 1e-9);
    EXPECT_NEAR(-0.7 * 4725.375 - 2.7 * 4217.625, -14695.35, 1e-9);
    EXPECT_NEAR(v.totalMass_kg(), 17280.0, 1e-9);
    EXPECT_NEAR(firstMomentX(v), -2.3 * 7925.0, 1e-8);
    EXPECT_NEAR(cw.mesh_inertia_kgm2[1][1], 4217.625 * (0.49 + 1.21) / 12, 1e-6 * 597.5);
    EXPECT_NEAR(cw.mesh_inertia_kgm2[0][0], 4217.625 * (3.61 + 1.21) / 12, 1e-6 * 1694.1);
}

TEST(MassBalance, ASolvedMassAtOrBelowZeroIsAnErrorWithTheValues) {
    VehicleSpec v = readVehicleSpec(kTraigo);
    // Counterweight moved onto x = -0.8, 0.1 m behind the frame: the rest's first moment
    // needs m_cw = (-14,695.35 + 6,260.1) / -0.1 = 84,352.5 kg and a negative frame.
    updPart(v, "chassis", "counterweight").center_m[0] = -0.8;
    try {
        updateMassProperties(v);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("vehicle.json: mass_balance"), std::string::npos) << m;
        EXPECT_NE(m.find("chassis/frame = -75409.5 kg"), std::string::npos) << m;
        EXPECT_NE(m.find("greater than zero"), std::string::npos) << m;
    }
}

TEST(MassBalance, ReaderErrorsNameTheFileAndTheField) {
    const std::string both = errorWithBalance(
        R"({"total_mass_kg": 17280, "com_x_m": -1, "axle_loads_kg": {"front": 9355, "rear": 7925},
            "solved_parts": ["chassis/frame", "chassis/counterweight"]})");
    EXPECT_NE(both.find("vehicle.json: mass_balance: give exactly one of"), std::string::npos) << both;
    const std::string sum = errorWithBalance(
        R"({"total_mass_kg": 17280, "axle_loads_kg": {"front": 9355, "rear": 8000},
            "solved_parts": ["chassis/frame", "chassis/counterweight"]})");
    EXPECT_NE(sum.find("mass_balance.axle_loads_kg: front + rear = 17355 kg differs"), std::string::npos) << sum;
    const std::string missing = errorWithBalance(
        R"({"total_mass_kg": 17280, "com_x_m": -1, "solved_parts": ["chassis/frame", "chassis/ballast"]})");
    EXPECT_NE(missing.find("mass_balance.solved_parts[1]: body \"chassis\" has no part \"ballast\""), std::string::npos)
        << missing;
    const std::string same = errorWithBalance(
        R"({"total_mass_kg": 17280, "com_x_m": -1, "solved_parts": ["chassis/frame", "chassis/frame"]})");
    EXPECT_NE(same.find("is named twice"), std::string::npos) << same;
    const std::string spacing = errorWithBalance(
        R"({"total_mass_kg": 17280, "com_x_m": -1, "solved_parts": ["chassis/front_axle_housing", "hub_FL/hub_carrier_gearbox"]})");
    EXPECT_NE(spacing.find("at least 0.01 m apart"), std::string::npos) << spacing;
}

// A 12 kg box 0.3 x 0.4 x 0.5 m: S_xx = 12 0.3^2 / 12 = 0.09, S_yy = 0.16, S_zz = 0.25;
// Ixx = 0.41, Iyy = 0.34, Izz = 0.25. Iyy_scale 0.8: S_xx' = 0.8 x 0.34 - 0.25 = 0.022,
// so Iyy' = 0.272, Ixx' = 0.41, Izz' = 0.022 + 0.16 = 0.182. The limit is 0.25 / 0.34.
TEST(InertiaScale, PitchFactorSqueezesTheBodyForeAftAndKeepsRoll) {
    SolidPart box;
    box.shape = PartShape::Box;
    box.mass_kg = 12.0;
    box.center_m = {1, 2, 3};
    box.size_m = {0.3, 0.4, 0.5};
    const MassProperties mp = calcSolidMassProperties(box);
    const MassProperties s = scaleCentralInertia(mp, 1.0, 0.8);
    EXPECT_NEAR(s.inertia_kgm2[1][1], 0.8 * 0.34, 1e-15);
    EXPECT_NEAR(s.inertia_kgm2[0][0], 0.41, 1e-15);
    EXPECT_NEAR(s.inertia_kgm2[2][2], 0.182, 1e-15);
    EXPECT_EQ(s.mass_kg, 12.0);
    EXPECT_EQ(s.com_m, mp.com_m);
    EXPECT_EQ(checkInertiaPhysical(s.inertia_kgm2), "");
    EXPECT_NEAR(inertiaScaleLimit(mp, 1), 0.25 / 0.34, 1e-15);
    // Ixx_scale 1.5: S_yy' = 1.5 x 0.41 - 0.25 = 0.365, Ixx' = 0.615, Iyy stays 0.34.
    const MassProperties r = scaleCentralInertia(mp, 1.5, 1.0);
    EXPECT_NEAR(r.inertia_kgm2[0][0], 0.615, 1e-15);
    EXPECT_NEAR(r.inertia_kgm2[1][1], 0.34, 1e-15);
    EXPECT_NEAR(r.inertia_kgm2[2][2], 0.09 + 0.365, 1e-15);
    try {
        scaleCentralInertia(mp, 1.0, 0.7);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("Iyy_scale 0.7 is below its limit 0.735294"), std::string::npos)
            << e.what();
    }
}

// Products of inertia follow the stretch: unit point masses at (1, 1, 0), (-1, -1, 0),
// (0, 0, 1), (0, 0, -1) have S_xx = S_yy = S_zz = S_xy = 2, Iyy = 4. Iyy_scale 1.5 needs
// S_xx' = 6 - 2 = 4: x stretched by sqrt(2), the same as the points at (+-sqrt 2, +-1, 0).
TEST(InertiaScale, ProductsOfInertiaAreThoseOfTheStretchedBody) {
    auto points = [](double k) {
        std::vector<MassProperties> p(4);
        const Vec3d at[4] = {{k, 1, 0}, {-k, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (int i = 0; i < 4; ++i) {
            p[i].mass_kg = 1.0;
            p[i].com_m = at[i];
        }
        return combineMassProperties(p);
    };
    const MassProperties scaled = scaleCentralInertia(points(1.0), 1.0, 1.5);
    const MassProperties stretched = points(std::sqrt(2.0));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(scaled.inertia_kgm2[i][j], stretched.inertia_kgm2[i][j], 1e-12) << i << j;
    EXPECT_NEAR(scaled.inertia_kgm2[0][1], -2.0 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(scaled.inertia_kgm2[1][1], 6.0, 1e-12);
}

TEST(InertiaScale, ReadFromTheBodyAndBelowItsLimitNamesFileAndBody) {
    EXPECT_EQ(errorWithChassis([](nlohmann::json& chassis) { chassis["Iyy_scale"] = 0.8; }), "");
    const std::string e = errorWithChassis([](nlohmann::json& chassis) { chassis["Iyy_scale"] = 0.01; });
    EXPECT_NE(e.find("vehicle.json: bodies[0]: Iyy_scale 0.01 is below its limit"), std::string::npos) << e;
    const std::string r = errorWithChassis([](nlohmann::json& chassis) { chassis["Ixx_scale"] = 0.1; });
    EXPECT_NE(r.find("Ixx_scale 0.1 is below its limit"), std::string::npos) << r;
}

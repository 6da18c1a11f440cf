// The tilting mast: the held tilt cylinder's column law, the static push against the moment
// balance about the pivot, and the tilt mode against the column spring on the mast's inertia,
// each from a hand calculation on the vehicle file's box parts.
#include "bench/forklift_model.h"
#include "bench/held_cylinder_law.h"
#include "bench/interface_loads.h"
#include "bench/mast_spec.h"
#include "bench/modal_analysis.h"
#include "bench/payload.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"
#include "common/json_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

HeldCylinderSpec tiltCylinder() {
    HeldCylinderSpec s;
    s.bore_m = 0.11;
    s.rod_m = 0.06;
    s.stroke_m = 0.25;
    s.retracted_length_m = 0.6;
    s.dead_volume_m3 = 2e-4;
    s.bulk_modulus_Pa = 1e9;
    s.precharge_Pa = 1e6;
    return s;
}

/// The Traigo 80's file with its mast tilting, and (weldChassis) its chassis welded to ground.
VehicleSpec tiltingTraigo(bool weldChassis) {
    nlohmann::json doc = readJsonFile(kVehicle);
    doc["mast"]["model"] = "tilting";
    if (weldChassis)
        for (auto& j : doc["joints"])
            if (j["child"] == "chassis") j["type"] = "weld";
    return readVehicleSpecText(doc.dump(), kVehicle);
}

/// Hand figures of the mast and what it carries, from the box parts: the weight's moment
/// about the pivot's y axis and the inertia about it (box: m (a^2 + c^2) / 12 about its
/// centre, plus m r^2).
struct Carried {
    double mass_kg = 0, moment_N_m = 0, inertia_kgm2 = 0;
};
Carried carriedByTheMast(const VehicleSpec& v) {
    std::set<std::string> carried{v.mast.body};
    for (int pass = 0; pass < 5; ++pass)
        for (const auto& j : v.joints)
            if (carried.count(j.parent)) carried.insert(j.child);
    Carried c;
    for (const auto& b : v.bodies) {
        if (!carried.count(b.name)) continue;
        for (const SolidPart& p : b.parts) {
            EXPECT_EQ(p.shape, PartShape::Box) << p.name << ": the hand check takes boxes";
            const double dx = p.center_m[0] - v.mast.pivot_m[0], dz = p.center_m[2] - v.mast.pivot_m[2];
            c.mass_kg += p.mass_kg;
            c.moment_N_m += p.mass_kg * v.gravity_mps2 * dx;
            c.inertia_kgm2 +=
                p.mass_kg * (p.size_m[0] * p.size_m[0] + p.size_m[2] * p.size_m[2]) / 12 + p.mass_kg * (dx * dx + dz * dz);
        }
    }
    return c;
}

/// A cylinder's lever about the pivot: the y moment of a unit push on the mast end.
double lever(const VehicleSpec& v, const TiltCylinderSpec& t) {
    const double lx = t.mast_point_m[0] - t.parent_point_m[0], lz = t.mast_point_m[2] - t.parent_point_m[2];
    const double L = std::hypot(lx, lz, t.mast_point_m[1] - t.parent_point_m[1]);
    return ((t.mast_point_m[2] - v.mast.pivot_m[2]) * lx - (t.mast_point_m[0] - v.mast.pivot_m[0]) * lz) / L;
}

double column(const VehicleSpec& v, const TiltCylinderSpec& t, double* x0 = nullptr) {
    const double L = std::hypot(t.mast_point_m[0] - t.parent_point_m[0], t.mast_point_m[1] - t.parent_point_m[1],
                                t.mast_point_m[2] - t.parent_point_m[2]);
    const double x = L - v.mast.cylinder.retracted_length_m;
    if (x0) *x0 = x;
    const HeldCylinderSpec& s = v.mast.cylinder;
    const double A = M_PI / 4 * s.bore_m * s.bore_m, Ar = A - M_PI / 4 * s.rod_m * s.rod_m;
    const double Vc = s.dead_volume_m3 + A * x, Vr = s.dead_volume_m3 + Ar * (s.stroke_m - x);
    return s.bulk_modulus_Pa * (A * A / Vc + Ar * Ar / Vr);  // the textbook column spring
}

}  // namespace

TEST(HeldCylinderLaw, HoldsItsStaticPushWithTheIdleChamberAtThePrecharge) {
    const HeldCylinderSpec s = tiltCylinder();
    const double A = M_PI / 4 * 0.11 * 0.11, Ar = A - M_PI / 4 * 0.06 * 0.06;
    const HeldCylinderState push = calcHeldCylinder(s, 0.12, 8000.0, 0.12);
    EXPECT_NEAR(push.push_N, 8000.0, 1e-6);
    EXPECT_NEAR(push.rodPressure_Pa, 1e6, 1e-6);
    EXPECT_NEAR(push.capPressure_Pa, (8000.0 + Ar * 1e6) / A, 1e-3);
    const HeldCylinderState pull = calcHeldCylinder(s, 0.12, -6000.0, 0.12);
    EXPECT_NEAR(pull.push_N, -6000.0, 1e-6);
    EXPECT_NEAR(pull.capPressure_Pa, 1e6, 1e-6);
}

TEST(HeldCylinderLaw, IsTheColumnSpringForSmallStrokesAndCavitatesInsteadOfPulling) {
    const HeldCylinderSpec s = tiltCylinder();
    const double A = M_PI / 4 * 0.11 * 0.11, Ar = A - M_PI / 4 * 0.06 * 0.06, x0 = 0.12;
    const double k = 1e9 * (A * A / (2e-4 + A * x0) + Ar * Ar / (2e-4 + Ar * (0.25 - x0)));
    EXPECT_NEAR(calcHeldCylinderStiffness(s, x0), k, 1e-9 * k);
    const double h = 1e-7;
    const double slope = (calcHeldCylinder(s, x0, -5000.0, x0 - h).push_N - calcHeldCylinder(s, x0, -5000.0, x0 + h).push_N) / (2 * h);
    EXPECT_NEAR(slope, k, 1e-5 * k);
    // Pulled 5 mm out the cap chamber (1.7 l) loses 0.048 l: beta ln(V / V0) = -28 MPa, far
    // below its 1 MPa: it cavitates, and only the rod side holds.
    const HeldCylinderState out = calcHeldCylinder(s, x0, -5000.0, x0 + 0.005);
    EXPECT_LT(out.capPressure_Pa, 0.0);
    EXPECT_NEAR(out.push_N, -Ar * out.rodPressure_Pa, 1e-9 * std::abs(out.push_N));
}

TEST(TiltingMast, TheCylindersHoldTheMastsWeightMomentAboutThePivot) {
    const VehicleSpec v = tiltingTraigo(false);
    const ForkliftModel model(v, ObstacleDefinition{});
    ASSERT_EQ(model.cylinders().size(), 2u);
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    const Carried c = carriedByTheMast(v);
    double levers = 0;
    for (const auto& t : v.mast.tilt_cylinders) levers += lever(v, t);
    const double handPush = -c.moment_N_m / levers;  // each cylinder's share, tension negative
    EXPECT_LT(handPush, 0.0);  // the mast leans forward on cylinders that pull it back
    double verticalOnMast = 0;
    for (const auto& cyl : model.cylinders()) {
        const HeldCylinder::Reading r = cyl.force->read(eq.state);
        // At rest the chassis pitches by 0.27 deg: the moment and the levers move by less
        // than 1 %.
        EXPECT_NEAR(r.force_N, handPush, 0.01 * std::abs(handPush)) << cyl.spec->name;
        const double L = std::hypot(cyl.spec->mast_point_m[0] - cyl.spec->parent_point_m[0],
                                    cyl.spec->mast_point_m[2] - cyl.spec->parent_point_m[2]);
        verticalOnMast += r.force_N * (cyl.spec->mast_point_m[2] - cyl.spec->parent_point_m[2]) / L;
    }
    // The pin takes the rest of the weight: on the chassis, m g - (cylinders' lift) downwards.
    const InterfaceLoads loads(model);
    int pins = 0;
    for (const InterfaceLoad& l : loads.calcLoads(eq.state))
        if (l.name == "mast") {
            ++pins;
            EXPECT_NEAR(l.force_G[2], -(c.mass_kg * v.gravity_mps2 - verticalOnMast), 0.005 * c.mass_kg * v.gravity_mps2);
        }
    EXPECT_EQ(pins, 1);
    // Its channels in loads.csv.
    TimeHistory h;
    loads.addChannels(h);
    loads.appendSample(eq.state, h);
    EXPECT_NEAR(h.get("tilt_L_F").values.at(0), model.cylinders()[0].force->read(eq.state).force_N, 1e-9);
    EXPECT_GT(h.get("tilt_L_p_rod").values.at(0), v.mast.cylinder.precharge_Pa);  // the loaded side
}

TEST(TiltingMast, ARaisedPayloadOnTheForksLoadsTheCylindersByItsMomentAboutThePivot) {
    // 4 t at 2 m, 0.85 m ahead of the pivot: 33.4 kN m more to hold, -20.9 kN more per
    // cylinder on the 0.80 m levers.
    PayloadDefinition load;
    load.mass_kg = 4000;
    load.com_m = {1.2, 0, 2.0};
    load.inertia_kgm2 = {1500, 1500, 1500};
    const VehicleSpec empty = tiltingTraigo(false);
    const VehicleSpec v = withPayload(empty, load, "test.json: payload");
    const ForkliftModel model(v, ObstacleDefinition{});
    EquilibriumResult eq = calcStaticEquilibrium(model);
    model.system().realize(eq.state, SimTK::Stage::Acceleration);
    double levers = 0;
    for (const auto& t : v.mast.tilt_cylinders) levers += lever(v, t);
    const double moment = carriedByTheMast(empty).moment_N_m + 4000 * v.gravity_mps2 * (1.2 - v.mast.pivot_m[0]);
    const double handPush = -moment / levers;
    for (const auto& cyl : model.cylinders()) {
        const HeldCylinder::Reading r = cyl.force->read(eq.state);
        EXPECT_NEAR(r.force_N, handPush, 0.01 * std::abs(handPush)) << cyl.spec->name;
        // The rod side carries the pull: (A_cap p_pre - F) / A_rod.
        const HeldCylinderSpec& s = v.mast.cylinder;
        const double A = M_PI / 4 * s.bore_m * s.bore_m, Ar = A - M_PI / 4 * s.rod_m * s.rod_m;
        EXPECT_NEAR(r.column.rodPressure_Pa, (A * s.precharge_Pa - handPush) / Ar, 0.01 * (A * s.precharge_Pa - handPush) / Ar);
    }
}

TEST(TiltingMast, OnAFixedChassisTheTiltModeIsTheColumnSpringOnTheMastsInertia) {
    const VehicleSpec v = tiltingTraigo(true);
    const ForkliftModel model(v, ObstacleDefinition{});
    const std::vector<Mode> modes = calcModes(linearise(model, calcStaticEquilibrium(model).state));
    double kRotation = 0;
    for (const auto& t : v.mast.tilt_cylinders) kRotation += column(v, t) * lever(v, t) * lever(v, t);
    const double hand_hz = std::sqrt(kRotation / carriedByTheMast(v).inertia_kgm2) / (2 * M_PI);
    int found = 0;
    for (const Mode& m : modes) {
        EXPECT_NE(m.label, "bounce");  // a welded chassis has no body lines
        if (m.label != "mast_tilt") continue;
        ++found;
        EXPECT_NEAR(m.undamped_hz, hand_hz, 0.01 * hand_hz);
    }
    EXPECT_EQ(found, 1);
}

TEST(TiltingMast, TheBodyLinesBarelyMoveAndTheRigidMastHasNoCylinders) {
    const ForkliftModel rigid(readVehicleSpec(kVehicle), ObstacleDefinition{});
    EXPECT_TRUE(rigid.cylinders().empty());
    const ForkliftModel tilting(tiltingTraigo(false), ObstacleDefinition{});
    auto lines = [](const ForkliftModel& m) {
        std::map<std::string, double> f;
        for (const Mode& mode : calcModes(linearise(m, calcStaticEquilibrium(m).state))) f[mode.label] = mode.frequency_hz;
        return f;
    };
    std::map<std::string, double> a = lines(rigid), b = lines(tilting);
    EXPECT_EQ(a.count("mast_tilt"), 0u);
    ASSERT_EQ(b.count("mast_tilt"), 1u);
    // The mast rings an order of magnitude above the body lines: they move by well under 1 %.
    EXPECT_GT(b["mast_tilt"], 5 * b["bounce"]);
    for (const char* label : {"bounce", "pitch", "roll"}) EXPECT_NEAR(b[label], a[label], 0.01 * a[label]) << label;
}

TEST(TiltingMast, ACylinderOutsideItsStrokeOrARodAsThickAsItsBoreIsRefused) {
    nlohmann::json doc = readJsonFile(kVehicle);
    doc["mast"]["tilt_cylinder"]["retracted_length_m"] = 0.2;  // 0.76 m apart: beyond 0.2 + 0.25
    try {
        readVehicleSpecText(doc.dump(), kVehicle);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mast.tilt_cylinders[0]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("tilt_L"), std::string::npos) << e.what();
    }
    doc = readJsonFile(kVehicle);
    doc["mast"]["tilt_cylinder"]["rod_m"] = 0.11;
    try {
        readVehicleSpecText(doc.dump(), kVehicle);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rod_m"), std::string::npos) << e.what();
    }
}

TEST(TiltingMast, ASwayingMastRingsSidewaysOnItsLateralSpringAndTheCylindersAgainstEachOther) {
    // Chassis held: the sway about the fore-aft axis through the pivot has the lateral spring,
    // the tilt cylinders' columns through their sway lever (r x e) . x, pushed one against the
    // other, and gravity's toppling -W h (the carried centre of mass h above the pivot), on
    // the inertia about that axis (box parts: m (b^2 + c^2) / 12 + m (dy^2 + dz^2)).
    const VehicleSpec v = tiltingTraigo(true);
    ASSERT_TRUE(v.mast.sways()) << "the Traigo 80's file gives its mast a lateral compliance";
    std::set<std::string> carried{v.mast.body};
    for (int pass = 0; pass < 5; ++pass)
        for (const auto& j : v.joints)
            if (carried.count(j.parent)) carried.insert(j.child);
    double inertia = 0, toppling = 0;
    for (const auto& b : v.bodies) {
        if (!carried.count(b.name)) continue;
        for (const SolidPart& p : b.parts) {
            const double dy = p.center_m[1] - v.mast.pivot_m[1], dz = p.center_m[2] - v.mast.pivot_m[2];
            inertia += p.mass_kg * (p.size_m[1] * p.size_m[1] + p.size_m[2] * p.size_m[2]) / 12 + p.mass_kg * (dy * dy + dz * dz);
            toppling += p.mass_kg * v.gravity_mps2 * dz;
        }
    }
    double stiffness = v.mast.lateral.stiffness_N_m_per_rad - toppling;
    for (const auto& t : v.mast.tilt_cylinders) {
        const double ex = t.mast_point_m[0] - t.parent_point_m[0], ey = t.mast_point_m[1] - t.parent_point_m[1],
                     ez = t.mast_point_m[2] - t.parent_point_m[2];
        const double L = std::hypot(ex, ey, ez);
        const double ry = t.mast_point_m[1] - v.mast.pivot_m[1], rz = t.mast_point_m[2] - v.mast.pivot_m[2];
        const double swayLever = (ry * ez - rz * ey) / L;
        stiffness += column(v, t) * swayLever * swayLever;
    }
    const double hand_hz = std::sqrt(stiffness / inertia) / (2 * M_PI);
    const ForkliftModel model(v, ObstacleDefinition{});
    int found = 0;
    for (const Mode& m : calcModes(linearise(model, calcStaticEquilibrium(model).state))) {
        if (m.label != "mast_lateral") continue;
        ++found;
        EXPECT_NEAR(m.undamped_hz, hand_hz, 0.01 * hand_hz);
        EXPECT_GT(std::abs(m.shape.at("mast_lateral")), 10 * std::abs(m.shape.at("mast_tilt"))) << "a sideways mode";
    }
    EXPECT_EQ(found, 1);
    // The tilt mode keeps its label and the pins' axis: the universal joint's second rotation.
    int tilts = 0;
    for (const Mode& m : calcModes(linearise(model, calcStaticEquilibrium(model).state))) tilts += m.label == "mast_tilt";
    EXPECT_EQ(tilts, 1);
}

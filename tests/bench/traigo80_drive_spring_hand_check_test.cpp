// Hand check of the drive's torsional stiffness on the Traigo 80: a 3-DOF pitch-plane model
// (heave z and pitch th of the rigid truck on its axle tyre springs, plus surge x) with the
// wheel-angle hold as a fore-aft spring at the ground line, against the full model's
// linearised modes. A hub-wheel spring k_theta on a wheel rolling without slip is the
// spring k_theta / r^2 on x + H th, the surge of the body point on the ground below the
// COM (H its height): the relative wheel angle is (x_c + r th) / r, x_c = x + (H - r) th
// the wheel centre's surge. Conditions where the two must agree: the patches hold (the
// friction slope 100 times steeper than bundled), the speed loop's damper negligible
// (0.01 Hz), and, as in the 2-DOF check, hub and cabin bushings 100 times stiffer.
// Everything on the 3-DOF side comes from the vehicle file.
#include "bench/forklift_model.h"
#include "bench/mass_properties.h"
#include "bench/modal_analysis.h"
#include "bench/static_equilibrium.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

using Mat3 = std::array<std::array<double, 3>, 3>;

double det3(const Mat3& a) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

struct Line {
    double hz = 0;
    double front = 0, rear = 0;  ///< heave of the front / rear axle in the shape
};

/// det(K - w^2 M) = 0 by a scan in frequency and bisection; shapes from the cross
/// product of two rows of K - w^2 M.
std::vector<Line> solveThreeDof(const Mat3& K, const Mat3& M, double a, double b) {
    auto f = [&](double hz) {
        const double w2 = std::pow(2 * M_PI * hz, 2);
        Mat3 D;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) D[i][j] = K[i][j] - w2 * M[i][j];
        return std::make_pair(det3(D), D);
    };
    std::vector<Line> lines;
    for (double lo = 0.05; lo < 30.0; lo += 0.01) {
        double hi = lo + 0.01, flo = f(lo).first;
        if (flo * f(hi).first > 0) continue;
        double l = lo;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (l + hi);
            if (f(mid).first * flo > 0) l = mid;
            else hi = mid;
        }
        const auto D = f(l).second;
        const double z = D[0][1] * D[1][2] - D[0][2] * D[1][1];
        const double th = D[0][2] * D[1][0] - D[0][0] * D[1][2];
        lines.push_back({l, z + a * th, z - b * th});
    }
    return lines;
}

/// The check at one contact-line spring per driven station [N/m].
void checkAt(double kContactLineSpring_N_per_m) {
    SCOPED_TRACE("contact-line spring " + std::to_string(kContactLineSpring_N_per_m) + " N/m per station");
    VehicleSpec spec = readVehicleSpec(kVehicle);
    for (auto& [axle, contact] : spec.contacts) contact.ground.stiction_velocity_mps *= 0.01;
    for (auto& b : spec.bushings)
        for (double& k : b.law.stiffness_translation_N_per_m) k *= 100.0;
    spec.drive.speed_bandwidth_hz = 0.01;
    const double g = spec.gravity_mps2;

    std::vector<MassProperties> bodies;
    for (const auto& body : spec.bodies) bodies.push_back(body.mass);
    const MassProperties truck = combineMassProperties(bodies);
    const double m = truck.mass_kg, W = m * g;

    // Axles, lever-rule loads, tyre deflections and linearised axle springs as in the 2-DOF.
    double xf = 0, xr = 0;
    int nf = 0, nr = 0, tyresFront = 0, tyresRear = 0, driven = 0;
    for (const auto& st : spec.stations) {
        const bool front = st.axle == "front";
        (front ? xf : xr) += spec.wheelCentre_m(st)[0];
        ++(front ? nf : nr);
        (front ? tyresFront : tyresRear) += static_cast<int>(st.tyres.size());
        driven += st.driven ? 1 : 0;
    }
    xf /= nf;
    xr /= nr;
    const double a = xf - truck.com_m[0], b = truck.com_m[0] - xr, L = a + b;
    const double loadFront = W * b / L, loadRear = W * a / L;
    auto deflection = [&](const ContactLawSpec& law, double load, int tyres) {
        return std::pow(load / tyres / law.stiffness_N_per_m_pow, 1.0 / law.exponent);
    };
    auto axleSpring = [&](const ContactLawSpec& law, double load, int tyres) {
        return tyres * law.exponent * law.stiffness_N_per_m_pow * std::pow(deflection(law, load, tyres), law.exponent - 1);
    };
    const ContactLawSpec& front = spec.contacts.at("front").ground;
    const ContactLawSpec& rear = spec.contacts.at("rear").ground;
    const double kf = axleSpring(front, loadFront, tyresFront), kr = axleSpring(rear, loadRear, tyresRear);
    const double unloaded = spec.stations.front().tyres.front().radius_m;
    const double rf = unloaded - deflection(front, loadFront, tyresFront);
    const double rr = unloaded - deflection(rear, loadRear, tyresRear);
    // COM height at rest: the design height less the axles' sink at the COM.
    const double H = truck.com_m[2] - (unloaded - rf) * b / L - (unloaded - rr) * a / L;

    // Mass: the body's pitch inertia without the wheels' own spin inertia, which enters
    // through the rolling wheels instead (wheel angle = wheel-centre surge / r).
    Mat3 M{};
    M[0][0] = m;
    M[1][1] = truck.inertia_kgm2[1][1];
    M[2][2] = m;
    for (const auto& st : spec.stations) {
        const double J = [&] {
            for (const auto& body : spec.bodies)
                if (body.name == st.wheel_body) return body.mass.inertia_kgm2[1][1];
            return 0.0;
        }();
        const double r = st.axle == "front" ? rf : rr, lever = H - r, mu = J / (r * r);
        M[1][1] += -J + mu * lever * lever;
        M[1][2] += mu * lever;
        M[2][1] += mu * lever;
        M[2][2] += mu;
    }
    // Stiffness: the 2-DOF's tyre springs, gravity's pitch term -sum F (H - r) (the loads
    // act below the wheel centres, which move forward as the nose rises), and the
    // contact-line spring on x + H th.
    const double kx = driven * kContactLineSpring_N_per_m;
    Mat3 K{};
    K[0][0] = kf + kr;
    K[0][1] = K[1][0] = kf * a - kr * b;
    K[1][1] = kf * a * a + kr * b * b - loadFront * (H - rf) - loadRear * (H - rr) + kx * H * H;
    K[1][2] = K[2][1] = kx * H;
    K[2][2] = kx;
    const std::vector<Line> hand = solveThreeDof(K, M, a, b);
    ASSERT_EQ(hand.size(), 3u);

    spec.drive.torsional_stiffness_N_m_per_rad = kContactLineSpring_N_per_m * rf * rf;
    const ForkliftModel model(spec, ObstacleDefinition{});
    const std::vector<Mode> modes = calcModes(linearise(model, calcStaticEquilibrium(model).state));

    // Each hand line against the nearest symmetric full-model mode (no roll in the hubs).
    // Budget from the 2-DOF check (0.4 % pitch, 0.2 % bounce, gravity now included) plus
    // the surge branch's own left-outs: the patch damper in series with the spring (its
    // rate 100 x 4.1e5 N s/m against k_x: a 1e-3 frequency shift), the hub's fore-aft
    // bushing in series (x100: 7.8e9 N/m) and the COM height and axle levers taken at
    // the design pitch (4 mm of COM shift over 1.05 m: 0.4 % in the lever, far less in
    // frequency). 0.5 %. With the bundled friction slope the patch slips at the surge
    // branch and the check does not hold (the bundled truck at 1e7 N/m: 5.8 Hz undamped,
    // damping ratio 0.3, against 6.36 Hz here).
    for (const Line& line : hand) {
        const Mode* best = nullptr;
        for (const auto& mode : modes) {
            const auto& s = mode.shape;
            if (std::abs(s.at("FL_z") - s.at("FR_z")) > 0.1 * std::abs(s.at("FL_z") + s.at("FR_z"))) continue;
            if (!best || std::abs(mode.undamped_hz - line.hz) < std::abs(best->undamped_hz - line.hz)) best = &mode;
        }
        ASSERT_NE(best, nullptr);
        EXPECT_NEAR(best->undamped_hz, line.hz, 0.005 * line.hz) << "hand line " << line.hz << " Hz";
        // Same front/rear phase in both.
        const double frontFull = best->shape.at("FL_z"), rearFull = best->shape.at("RL_z");
        EXPECT_GT(frontFull * rearFull * line.front * line.rear, 0.0) << "hand line " << line.hz << " Hz";
    }
    // The spring's signature: an antiphase line the 2-DOF does not have.
    int antiphase = 0;
    for (const Line& line : hand) antiphase += line.front * line.rear < 0 ? 1 : 0;
    EXPECT_EQ(antiphase, 2);
}

}  // namespace

// 1e6 N/m: a soft surge-pitch line below the pitch line; 1e7 N/m: the surge branch above
// the bounce line. The three lines stand apart in both.
TEST(Traigo80DriveSpringHandCheck, ThreeDofGivesTheLinearisedLinesWithTheWheelAngleHeld) {
    checkAt(1e6);
    checkAt(1e7);
}

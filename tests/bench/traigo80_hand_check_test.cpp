// Hand check of the bundled Traigo 80's two body lines: the rigid pitch-plane 2-DOF
// (bounce and pitch of the whole truck on the two axles' linearised tyre springs) against
// the full model's linearised modes, under the conditions where the two must agree:
// no drive (free-rolling wheels), ground friction near zero (no fore-aft drag at the
// contact patches), hub and cabin bushings 100 times stiffer (no compliance in series
// with the tyres, the cabin moves with the chassis). The 2-DOF is built from the vehicle
// file alone (body masses, COM, inertia, wheel centres, contact law), not from the model.
#include "bench/forklift_model.h"
#include "bench/mass_properties.h"
#include "bench/modal_analysis.h"
#include "bench/static_equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

/// The Traigo 80 with nothing but the rigid truck on its tyres in the pitch plane.
VehicleSpec rigidTruckOnTyres() {
    VehicleSpec spec = readVehicleSpec(kVehicle);
    for (auto& st : spec.stations) st.driven = false;
    for (auto& [axle, contact] : spec.contacts) {
        contact.ground.mu_static = 0.001;
        contact.ground.mu_dynamic = 0.001;
    }
    for (auto& b : spec.bushings)
        for (double& k : b.law.stiffness_translation_N_per_m) k *= 100.0;
    return spec;
}

struct TwoDofLines {
    double inPhase_hz = 0;    ///< front and rear hubs move together (bounce)
    double antiphase_hz = 0;  ///< front against rear (pitch)
};

/// m z'' + (kf + kr) z + (kf a - kr b) th = 0,
/// I th'' + (kf a - kr b) z + (kf a^2 + kr b^2) th = 0,
/// z the COM's heave, th the pitch (front up), a / b the front / rear axle ahead of /
/// behind the COM.
TwoDofLines solveTwoDof(double m, double I, double a, double b, double kf, double kr) {
    const double kzz = kf + kr, kzt = kf * a - kr * b, ktt = kf * a * a + kr * b * b;
    // det(K - w^2 M) = 0: m I w^4 - (kzz I + ktt m) w^2 + (kzz ktt - kzt^2) = 0
    const double p = kzz * I + ktt * m, q = kzz * ktt - kzt * kzt;
    const double root = std::sqrt(p * p - 4 * m * I * q);
    TwoDofLines lines;
    for (const double w2 : {(p - root) / (2 * m * I), (p + root) / (2 * m * I)}) {
        // Shape from the first row: th / z = -(kzz - w^2 m) / kzt.
        const double thPerZ = -(kzz - w2 * m) / kzt;
        const double front = 1 + a * thPerZ, rear = 1 - b * thPerZ;
        (front * rear > 0 ? lines.inPhase_hz : lines.antiphase_hz) = std::sqrt(w2) / (2 * M_PI);
    }
    return lines;
}

}  // namespace

TEST(Traigo80HandCheck, RigidTwoDofGivesTheLinearisedBounceAndPitch) {
    const VehicleSpec spec = rigidTruckOnTyres();
    const double g = spec.gravity_mps2;

    // Whole truck: mass, COM and pitch inertia about the COM, by the parallel-axis theorem.
    std::vector<MassProperties> bodies;
    for (const auto& b : spec.bodies) bodies.push_back(b.mass);
    const MassProperties truck = combineMassProperties(bodies);
    const double m = truck.mass_kg, I = truck.inertia_kgm2[1][1];

    // Axle positions from the wheel centres; each axle's tyre spring linearised at its
    // static load (K d^e -> e K d^(e-1) per tyre), the load shared by lever rule.
    double xf = 0, xr = 0;
    int nf = 0, nr = 0, tyresFront = 0, tyresRear = 0;
    for (const auto& st : spec.stations) {
        const bool front = st.axle == "front";
        (front ? xf : xr) += spec.wheelCentre_m(st)[0];
        ++(front ? nf : nr);
        (front ? tyresFront : tyresRear) += static_cast<int>(st.tyres.size());
    }
    xf /= nf;
    xr /= nr;
    const double a = xf - truck.com_m[0], b = truck.com_m[0] - xr, L = a + b;
    auto axleStiffness = [&](const ContactLawSpec& law, double axleLoad_N, int tyres) {
        const double d = std::pow(axleLoad_N / tyres / law.stiffness_N_per_m_pow, 1.0 / law.exponent);
        return tyres * law.exponent * law.stiffness_N_per_m_pow * std::pow(d, law.exponent - 1);
    };
    const double kf = axleStiffness(spec.contacts.at("front").ground, m * g * b / L, tyresFront);
    const double kr = axleStiffness(spec.contacts.at("rear").ground, m * g * a / L, tyresRear);
    const TwoDofLines hand = solveTwoDof(m, I, a, b, kf, kr);

    // The hand inputs of the vehicle README's hand check.
    EXPECT_NEAR(m, 17280.0, 1e-6);
    EXPECT_NEAR(a, 1.0548, 1e-3);
    EXPECT_NEAR(std::sqrt(I / m), 1.371, 2e-3);
    EXPECT_NEAR(kf, 5.63e6, 0.005 * 5.63e6);
    EXPECT_NEAR(kr, 3.36e6, 0.005 * 3.36e6);

    const ForkliftModel model(spec, ObstacleDefinition{});
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    const std::vector<Mode> modes = calcModes(linearise(model, eq.state));
    const Mode* bounce = nullptr;
    const Mode* pitch = nullptr;
    for (const auto& mode : modes) {
        if (mode.label == "bounce" && !bounce) bounce = &mode;
        if (mode.label == "pitch" && !pitch) pitch = &mode;
    }
    ASSERT_NE(bounce, nullptr);
    ASSERT_NE(pitch, nullptr);
    // Left out of the 2-DOF: gravity's pitch stiffness -W (h - R), the COM h = 0.79 m and
    // the hubs R = 0.39 m above the ground: -0.6 % of the pitch stiffness, -0.3 % in pitch
    // frequency; the bushings still in series with the tyres (x100: under 0.1 %); the
    // loads at the tilted equilibrium instead of the design position (0.1 % in load,
    // 0.03 % in stiffness); tyre damping (compared undamped). Budget: 0.4 % in pitch,
    // 0.2 % in bounce. A 1 % error in the pitch radius of gyration moves the pitch line
    // by about 1 %, so the tolerances still catch a mass-property slip.
    EXPECT_NEAR(pitch->undamped_hz, hand.antiphase_hz, 0.006 * hand.antiphase_hz);
    EXPECT_NEAR(bounce->undamped_hz, hand.inPhase_hz, 0.003 * hand.inPhase_hz);
    // And the hand check's own ordering for this truck: pitch below bounce.
    EXPECT_LT(hand.antiphase_hz, hand.inPhase_hz);
}

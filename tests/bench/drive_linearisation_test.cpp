// The drive in the linearised system, read back from the A matrix: the speed loop's
// damping and the torsional stiffness per driven wheel must be those of the bump run,
// computed here by hand from the vehicle file. Two models that differ only in the drive
// term under test are linearised about the same equilibrium (the drive exerts no force
// at rest), so M (A1 - A2) leaves the difference of that term alone: every other force
// (contacts, friction, bushings) cancels, finite-difference error included.
#include "bench/drive_motion.h"
#include "bench/forklift_model.h"
#include "bench/modal_analysis.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

LinearisedModel lineariseAtRest(const VehicleSpec& spec) {
    const ForkliftModel model(spec, ObstacleDefinition{});
    return linearise(model, calcStaticEquilibrium(model).state);
}

/// The velocity rows and the columns from `col0` on of M (A1 - A2): the difference of the
/// generalised forces per unit of the column's state, with A's sign (a damper gives -c, a
/// spring -k).
std::vector<double> forceDifference(const LinearisedModel& a1, const LinearisedModel& a2, int col0) {
    const int n = a1.size, p = a1.positions, nu = n - p, cols = n - col0;
    std::vector<double> out(std::size_t(nu) * cols, 0.0);
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < cols; ++j)
            for (int k = 0; k < nu; ++k)
                out[std::size_t(i) * cols + j] += a1.massMatrix[std::size_t(i) * nu + k] *
                                                  (a1.A[std::size_t(p + k) * n + col0 + j] -
                                                   a2.A[std::size_t(p + k) * n + col0 + j]);
    return out;
}

/// The rolling radius by hand: unloaded radius less the IMPACT deflection (K d^m = F) of a
/// front tyre under its lever-rule share of the weight.
double rollingRadiusByHand(const VehicleSpec& spec) {
    double xf = 0, xr = 0, comX = 0, radius = 0;
    int nf = 0, nr = 0, tyresFront = 0;
    for (const auto& st : spec.stations) {
        const bool front = st.axle == "front";
        (front ? xf : xr) += spec.wheelCentre_m(st)[0];
        ++(front ? nf : nr);
        if (front) tyresFront += static_cast<int>(st.tyres.size());
        if (st.driven) radius = st.tyres.front().radius_m;
    }
    for (const auto& b : spec.bodies) comX += b.mass.mass_kg * b.mass.com_m[0];
    comX /= spec.totalMass_kg();
    xf /= nf;
    xr /= nr;
    const double frontLoad_N = spec.totalMass_kg() * spec.gravity_mps2 * (comX - xr) / (xf - xr);
    const ContactLawSpec& law = spec.contacts.at("front").ground;
    return radius - std::pow(frontLoad_N / tyresFront / law.stiffness_N_per_m_pow, 1.0 / law.exponent);
}

int drivenWheels(const VehicleSpec& spec) {
    int n = 0;
    for (const auto& st : spec.stations) n += st.driven ? 1 : 0;
    return n;
}

/// Checks that `diff` (nu x cols) is `expected` at `count` entries, each alone in its row
/// and column, and zero elsewhere (relative to `expected`).
void expectIsolatedEntries(const std::vector<double>& diff, int cols, double expected, int count,
                           double relTol) {
    int found = 0;
    for (std::size_t i = 0; i < diff.size(); ++i) {
        if (std::abs(diff[i]) < 1e-6 * std::abs(expected)) continue;
        EXPECT_NEAR(diff[i], expected, relTol * std::abs(expected)) << "entry " << i / cols << ", " << i % cols;
        ++found;
    }
    EXPECT_EQ(found, count);
}

}  // namespace

TEST(DriveLinearisation, SpeedLoopDampingUsesTheRollingRadius) {
    VehicleSpec slow = readVehicleSpec(kVehicle);
    ASSERT_EQ(slow.drive.control, DriveControl::SpeedController);
    VehicleSpec fast = slow;
    fast.drive.speed_bandwidth_hz = slow.drive.speed_bandwidth_hz + 1.0;
    const LinearisedModel a = lineariseAtRest(fast), b = lineariseAtRest(slow);
    ASSERT_EQ(a.size, b.size);

    // c = 2 pi f_bw (m / n) r^2 per driven wheel; a 1 Hz step in f_bw changes it by
    // 2 pi (m / n) r^2. The hand radius differs from the model's by the lever-rule load
    // against the tilted equilibrium's (0.1 % in load, 0.08 % in deflection, 5e-5 in r),
    // so 0.05 % on c; the default 1 m radius would be 6.7 times off.
    const double r = rollingRadiusByHand(slow);
    EXPECT_NEAR(r, 0.387, 0.001);
    const double dc = 2 * M_PI * 1.0 * slow.totalMass_kg() / drivenWheels(slow) * r * r;
    const int velocities = a.size - a.positions;
    expectIsolatedEntries(forceDifference(a, b, a.positions), velocities, -dc, drivenWheels(slow), 5e-4);
}

TEST(DriveLinearisation, TorsionalStiffnessActsOnTheWheelAngle) {
    VehicleSpec soft = readVehicleSpec(kVehicle);
    soft.drive.torsional_stiffness_N_m_per_rad = 1e5;
    VehicleSpec stiff = soft;
    stiff.drive.torsional_stiffness_N_m_per_rad = 4e5;
    const LinearisedModel a = lineariseAtRest(stiff), b = lineariseAtRest(soft);
    ASSERT_EQ(a.positions, b.positions);
    // The held wheel angles are position states now: one per driven wheel more than without.
    EXPECT_EQ(a.positions, lineariseAtRest(readVehicleSpec(kVehicle)).positions + drivenWheels(soft));
    // -dk on each driven wheel's spin row and angle column, nothing else: the torque is
    // linear in the angle, so only the finite differences' rounding is left (1e-6).
    expectIsolatedEntries(forceDifference(a, b, 0), a.size, -(4e5 - 1e5), drivenWheels(soft), 1e-6);
}

TEST(DriveLinearisation, TorsionalStiffnessDefaultsToNoneAndNeedsTheSpeedController) {
    EXPECT_EQ(readVehicleSpec(kVehicle).drive.torsional_stiffness_N_m_per_rad, 0.0);
    nlohmann::json v = nlohmann::json::parse(std::ifstream(kVehicle));
    v["drive"]["torsional_stiffness_N_m_per_rad"] = 2e6;
    EXPECT_EQ(readVehicleSpecText(v.dump(), kVehicle).drive.torsional_stiffness_N_m_per_rad, 2e6);
    auto messageOf = [&](const nlohmann::json& edited) {
        try {
            readVehicleSpecText(edited.dump(), kVehicle);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    v["drive"]["torsional_stiffness_N_m_per_rad"] = -1.0;
    EXPECT_NE(messageOf(v).find("vehicle.json: drive.torsional_stiffness_N_m_per_rad"), std::string::npos)
        << messageOf(v);
    v["drive"]["torsional_stiffness_N_m_per_rad"] = 2e6;
    v["drive"]["control"] = "prescribed_spin";
    const std::string m = messageOf(v);
    EXPECT_NE(m.find("vehicle.json: drive.torsional_stiffness_N_m_per_rad"), std::string::npos) << m;
    EXPECT_NE(m.find("speed_controller"), std::string::npos) << m;
}

TEST(DriveLinearisation, ReferenceAngleIsTheIntegralOfTheRunUpSpeed) {
    const DriveLaw law{3.0, 2.0};
    // Simpson's rule on the cubic speed law is exact on the ramp (a cubic) and after it.
    auto simpson = [&](double a, double b) {
        return (b - a) / 6 * (law.speedAt(a) + 4 * law.speedAt((a + b) / 2) + law.speedAt(b));
    };
    EXPECT_DOUBLE_EQ(law.distanceAt(0.0), 0.0);
    EXPECT_NEAR(law.distanceAt(0.7), simpson(0.0, 0.7), 1e-12);
    EXPECT_NEAR(law.distanceAt(2.0), 3.0, 1e-12);  // V T / 2
    EXPECT_NEAR(law.distanceAt(3.5), 3.0 + 3.0 * 1.5, 1e-12);
}

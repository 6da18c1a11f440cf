// TMeasy's longitudinal characteristic checked against its defining properties (the
// initial slope dF0, the maximum F_M at s_M with zero slope, the sliding value F_S from
// s_S on, odd symmetry, the load parabola through the two given loads), and its
// first-order tread dynamics against their closed forms: the steady state is the
// characteristic, a slip step relaxes over f* / c_x, and a braked tyre at standstill holds
// a load below F_S without creeping and slides above it.
#include "bench/tmeasy_longitudinal.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace forkbench;

namespace {

/// The figures documented for a solid forklift tyre (data/vehicles/traigo80/README.md).
TmeasyLongitudinalSpec solidTyre() {
    TmeasyLongitudinalSpec t;
    t.payload_N = 30e3;
    t.initial_slope_N[0] = 450e3, t.initial_slope_N[1] = 840e3;
    t.max_force_N[0] = 22.5e3, t.max_force_N[1] = 42e3;
    t.max_slip[0] = 0.12, t.max_slip[1] = 0.14;
    t.sliding_force_N[0] = 18e3, t.sliding_force_N[1] = 33e3;
    t.sliding_slip[0] = 0.6, t.sliding_slip[1] = 0.8;
    t.stiffness_N_per_m = 3e6;
    t.damping_N_s_per_m = 2e4;
    t.numerical_velocity_mps = 0.01;
    return t;
}

const TmeasyCurve kNominal = calcTmeasyCurve(solidTyre(), 30e3);

/// Classic fourth-order Runge-Kutta on y' = f(y), fixed step.
template <class Y>
Y rk4(const std::function<Y(const Y&)>& f, Y y, double h, int steps) {
    for (int i = 0; i < steps; ++i) {
        const Y k1 = f(y), k2 = f(y + k1 * (h / 2)), k3 = f(y + k2 * (h / 2)), k4 = f(y + k3 * h);
        y = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6);
    }
    return y;
}

/// Position, velocity and tread deflection of a braked (non-rolling) wheel of mass m
/// pushed by a constant force along the road.
struct Sliding {
    double x = 0, v = 0, xe = 0;
    Sliding operator+(const Sliding& o) const { return {x + o.x, v + o.v, xe + o.xe}; }
    Sliding operator*(double k) const { return {x * k, v * k, xe * k}; }
};

}  // namespace

TEST(TmeasyLongitudinal, InitialSlopeIsDF0) {
    for (double s : {1e-6, 1e-7}) EXPECT_NEAR(calcTmeasyForce(kNominal, s) / s, 450e3, 450e3 * 1e-4);
    EXPECT_DOUBLE_EQ(calcTmeasySecant(kNominal, 0.0), 450e3);
}

TEST(TmeasyLongitudinal, MaximumFMAtSMWithZeroSlope) {
    EXPECT_NEAR(calcTmeasyForce(kNominal, 0.12), 22.5e3, 1e-9 * 22.5e3);
    const double h = 1e-5;
    const double left = (calcTmeasyForce(kNominal, 0.12) - calcTmeasyForce(kNominal, 0.12 - h)) / h;
    const double right = (calcTmeasyForce(kNominal, 0.12 + h) - calcTmeasyForce(kNominal, 0.12)) / h;
    // Against dF0 = 450e3 N per unit slip, a slope of a few N is zero.
    EXPECT_NEAR(left, 0.0, 10.0);
    EXPECT_NEAR(right, 0.0, 10.0);
    for (double s = 0.0; s <= 3.0; s += 1e-3) EXPECT_LE(calcTmeasyForce(kNominal, s), 22.5e3 * (1 + 1e-12)) << s;
}

TEST(TmeasyLongitudinal, RisesToTheMaximumThenFallsToTheSlidingValue) {
    double previous = 0;
    for (double s = 1e-3; s <= 0.12; s += 1e-3) {
        EXPECT_GT(calcTmeasyForce(kNominal, s), previous) << s;
        previous = calcTmeasyForce(kNominal, s);
    }
    previous = calcTmeasyForce(kNominal, 0.12);
    for (double s = 0.121; s <= 0.6; s += 1e-3) {
        EXPECT_LE(calcTmeasyForce(kNominal, s), previous + 1e-9) << s;
        previous = calcTmeasyForce(kNominal, s);
    }
    EXPECT_NEAR(calcTmeasyForce(kNominal, 0.6), 18e3, 1e-9 * 18e3);
    for (double s : {0.6, 0.61, 1.0, 5.0, 1e3}) EXPECT_DOUBLE_EQ(calcTmeasyForce(kNominal, s), 18e3) << s;
}

TEST(TmeasyLongitudinal, IsOdd) {
    for (double s : {1e-4, 0.05, 0.12, 0.3, 0.6, 2.0}) {
        EXPECT_DOUBLE_EQ(calcTmeasyForce(kNominal, -s), -calcTmeasyForce(kNominal, s)) << s;
        EXPECT_DOUBLE_EQ(calcTmeasySecant(kNominal, -s), calcTmeasySecant(kNominal, s)) << s;
    }
    EXPECT_EQ(calcTmeasyForce(kNominal, 0.0), 0.0);
}

TEST(TmeasyLongitudinal, FollowsTheLoadThroughBothGivenLoads) {
    const TmeasyLongitudinalSpec t = solidTyre();
    const TmeasyCurve twice = calcTmeasyCurve(t, 60e3);
    EXPECT_NEAR(twice.initialSlope_N, 840e3, 1e-6);
    EXPECT_NEAR(twice.maxForce_N, 42e3, 1e-6);
    EXPECT_NEAR(twice.slidingForce_N, 33e3, 1e-6);
    EXPECT_DOUBLE_EQ(twice.maxSlip, 0.14);
    EXPECT_DOUBLE_EQ(twice.slidingSlip, 0.8);
    EXPECT_NEAR(kNominal.maxForce_N, 22.5e3, 1e-6);
    // By hand on the parabola at 1.5 Fz_N: 1.5 (2 * 22.5 - 21 - (22.5 - 21) 1.5) = 32.625 kN.
    EXPECT_NEAR(calcTmeasyCurve(t, 45e3).maxForce_N, 32.625e3, 1e-6);
    const TmeasyCurve none = calcTmeasyCurve(t, 0.0);
    EXPECT_EQ(none.maxForce_N, 0.0);
    EXPECT_EQ(none.initialSlope_N, 0.0);
    // Impacts load a tyre several times its payload: never less force for more load.
    double previous = 0;
    for (double load = 0; load <= 40 * 30e3; load += 3e3) {
        const double f = calcTmeasyCurve(t, load).maxForce_N;
        EXPECT_GE(f, previous) << load;
        previous = f;
    }
}

TEST(TmeasyLongitudinal, SteadyTreadGivesTheCharacteristic) {
    const TmeasyLongitudinalSpec t = solidTyre();
    const double rolling = 3.0;
    for (double vsx : {-0.9, -0.15, -0.01, 0.02, 0.3}) {
        // The slip this model sees, then the deflection that carries that force.
        const double slip = calcTmeasyTread(t, 30e3, 0.0, vsx, rolling).slip;
        const double xe = calcTmeasyForce(kNominal, slip) / t.stiffness_N_per_m;
        const TmeasyTread steady = calcTmeasyTread(t, 30e3, xe, vsx, rolling);
        EXPECT_NEAR(steady.rate_mps, 0.0, 1e-12) << vsx;
        EXPECT_NEAR(steady.force_N, calcTmeasyForce(kNominal, slip), 1e-6) << vsx;
        // Rolling at 3 m/s, the regularisation (v_N = 0.01 m/s) barely moves TMeasy's slip.
        EXPECT_NEAR(slip, -vsx / (rolling + 0.01 * std::tanh(std::abs(vsx) / 0.01)), 1e-15) << vsx;
    }
}

TEST(TmeasyLongitudinal, ASlipStepRelaxesOverSecantOverStiffness) {
    TmeasyLongitudinalSpec t = solidTyre();
    t.damping_N_s_per_m = 0;  // a pure first-order lag of the force
    const double rolling = 3.0, vsx = -0.06;
    const double slip = calcTmeasyTread(t, 30e3, 0.0, vsx, rolling).slip;
    const double length = calcTmeasySecant(kNominal, slip) / t.stiffness_N_per_m;  // f* / c_x
    const double tau = length / (rolling + 0.01 * std::tanh(0.06 / 0.01));
    const std::function<double(const double&)> rate = [&](const double& xe) {
        return calcTmeasyTread(t, 30e3, xe, vsx, rolling).rate_mps;
    };
    const int steps = 2000;
    const double xe = rk4(rate, 0.0, tau / steps, steps);
    const double force = calcTmeasyTread(t, 30e3, xe, vsx, rolling).force_N;
    EXPECT_NEAR(force / calcTmeasyForce(kNominal, slip), 1 - std::exp(-1.0), 1e-9);
    EXPECT_GT(length, 0.10);  // the solid tyre's relaxation length: about 0.15 m
    EXPECT_LT(length, 0.16);
}

TEST(TmeasyLongitudinal, ABrakedTyreAtStandstillHoldsWithoutCreeping) {
    const TmeasyLongitudinalSpec t = solidTyre();
    const double m = 3e3, hold = 0.5 * kNominal.slidingForce_N, ramp_s = 2.0;
    double time = 0;
    // The push rises smoothly to half the sliding force over 2 s, then stays.
    const std::function<Sliding(const Sliding&)> f = [&](const Sliding& y) {
        const double r = std::min(1.0, time / ramp_s);
        const TmeasyTread tread = calcTmeasyTread(t, 30e3, y.xe, y.v, 0.0);  // no spin: v_sx = v
        return Sliding{y.v, (hold * r * r * (3 - 2 * r) + tread.force_N) / m, tread.rate_mps};
    };
    const double h = 1e-4;
    Sliding y;
    auto advance = [&](double until) {
        while (time < until - h / 2) {
            y = rk4(f, y, h, 1);
            time += h;
        }
    };
    advance(8.0);
    const Sliding at8 = y;
    advance(10.0);
    // Held: once the push is constant the transient decays and nothing creeps (TMeasy's
    // own regularisation would creep at v_N F / dF0 = 0.2 mm/s here, 0.4 mm over 2 s).
    EXPECT_NEAR(y.x - at8.x, 0.0, 1e-9);
    EXPECT_NEAR(y.v, 0.0, 1e-9);
    // The tread at standstill stiffens as it unloads and softens as it loads
    // (dx_e = -dx (1 - |F| / F_S), as LuGre's bristles): the quasi-static displacement is
    // -(F_S / c_x) ln(1 - F / F_S), 4.16 mm at half the sliding force (3.0 mm if linear).
    const double expected = -kNominal.slidingForce_N / t.stiffness_N_per_m * std::log(1 - hold / kNominal.slidingForce_N);
    EXPECT_NEAR(y.x, expected, 0.02 * expected);
}

TEST(TmeasyLongitudinal, ABrakedTyrePushedBeyondTheSlidingForceSlides) {
    const TmeasyLongitudinalSpec t = solidTyre();
    const double m = 3e3, push = 1.5 * kNominal.slidingForce_N;
    const std::function<Sliding(const Sliding&)> f = [&](const Sliding& y) {
        const TmeasyTread tread = calcTmeasyTread(t, 30e3, -y.xe, -y.v, 0.0);  // pushed backwards: mirrored
        return Sliding{y.v, (push - tread.force_N) / m, -tread.rate_mps};
    };
    const Sliding a = rk4(f, Sliding{}, 1e-4, 10000), b = rk4(f, a, 1e-4, 10000);
    // Sliding at F_S: the rest of the push accelerates the wheel.
    EXPECT_NEAR((b.v - a.v) / 1.0, (push - kNominal.slidingForce_N) / m, 0.01 * (push - kNominal.slidingForce_N) / m);
}

TEST(TmeasyLongitudinal, RejectsFiguresThatMakeNoCharacteristic) {
    TmeasyLongitudinalSpec t = solidTyre();
    t.max_slip[0] = 0.7;  // beyond the sliding slip
    EXPECT_THROW(validateTmeasyLongitudinal(t, "f.json: tyre_contacts.front.ground.tmeasy_longitudinal"), InputError);
    t = solidTyre();
    t.initial_slope_N[0] = 100e3;  // below F_M / s_M = 187.5e3
    try {
        validateTmeasyLongitudinal(t, "f.json: x");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("f.json: x.initial_slope_N[0]"), std::string::npos) << e.what();
    }
    t = solidTyre();
    t.max_force_N[1] = 50e3;  // more than twice: not degressive
    EXPECT_THROW(validateTmeasyLongitudinal(t, "x"), InputError);
    EXPECT_NO_THROW(validateTmeasyLongitudinal(solidTyre(), "x"));
}

#include "bench/tmeasy_longitudinal.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

/// TMeasy's load parabola through (0, 0), (1, Y_N), (2, Y_2N) in x = Fz / Fz_N, held at
/// its vertex beyond it.
double onLoadParabola(const double (&y)[2], double x) {
    const double a = 2 * y[0] - 0.5 * y[1];   // slope at zero load
    const double b = y[0] - 0.5 * y[1];       // curvature term (>= 0: degressive)
    if (b > 0) x = std::min(x, a / (2 * b));  // the vertex
    return x * (a - b * x);
}

/// Linear in x between the two loads, held outside them.
double betweenLoads(const double (&y)[2], double x) { return y[0] + (y[1] - y[0]) * std::clamp(x - 1.0, 0.0, 1.0); }

}  // namespace

TmeasyCurve calcTmeasyCurve(const TmeasyLongitudinalSpec& spec, double load_N) {
    const double x = std::max(0.0, load_N) / spec.payload_N;
    return {onLoadParabola(spec.initial_slope_N, x), onLoadParabola(spec.max_force_N, x),
            betweenLoads(spec.max_slip, x), onLoadParabola(spec.sliding_force_N, x), betweenLoads(spec.sliding_slip, x)};
}

double calcTmeasyForce(const TmeasyCurve& c, double slip) {
    const double s = std::abs(slip);
    double f;
    if (s <= c.maxSlip) {
        const double sigma = s / c.maxSlip;
        const double denominator = 1 + sigma * (sigma + c.initialSlope_N * c.maxSlip / c.maxForce_N - 2);
        f = c.initialSlope_N * s / denominator;
    } else if (s < c.slidingSlip) {
        const double sigma = (s - c.maxSlip) / (c.slidingSlip - c.maxSlip);
        f = c.maxForce_N - (c.maxForce_N - c.slidingForce_N) * sigma * sigma * (3 - 2 * sigma);
    } else {
        f = c.slidingForce_N;
    }
    return slip < 0 ? -f : f;
}

double calcTmeasySecant(const TmeasyCurve& c, double slip) {
    const double s = std::abs(slip);
    if (s <= c.maxSlip) {  // dF0 / denominator: no 0 / 0 at s = 0
        const double sigma = s / c.maxSlip;
        return c.initialSlope_N / (1 + sigma * (sigma + c.initialSlope_N * c.maxSlip / c.maxForce_N - 2));
    }
    return calcTmeasyForce(c, s) / s;
}

TmeasyTread calcTmeasyTread(const TmeasyLongitudinalSpec& spec, double load_N, double deflection_m,
                            double slipVelocity_mps, double rollingSpeed_mps) {
    const TmeasyCurve curve = calcTmeasyCurve(spec, load_N);
    const double vN = spec.numerical_velocity_mps;
    const double v = rollingSpeed_mps + vN * std::tanh(std::abs(slipVelocity_mps) / vN);
    TmeasyTread t;
    t.slip = v > 0 ? -slipVelocity_mps / v : 0.0;
    const double secant = calcTmeasySecant(curve, t.slip);
    const double cx = spec.stiffness_N_per_m, dx = spec.damping_N_s_per_m;
    // The floor only keeps 0 / 0 away when the tyre neither rolls nor slips at a vanishing
    // load (the numerator is zero there too).
    t.rate_mps = -(v * cx * deflection_m + secant * slipVelocity_mps) / std::max(v * dx + secant, 1e-9);
    t.force_N = cx * deflection_m + dx * t.rate_mps;
    return t;
}

void validateTmeasyLongitudinal(const TmeasyLongitudinalSpec& s, const std::string& where) {
    auto fail = [&](const std::string& field, const std::string& rule) {
        throw InputError(where + "." + field + ": " + rule);
    };
    if (!(s.payload_N > 0)) fail("payload_N", "must be > 0");
    const char* loads[2] = {"at the payload", "at twice the payload"};
    for (int i = 0; i < 2; ++i) {
        std::ostringstream at;
        at << "[" << i << "] (" << loads[i] << ")";
        if (!(s.max_slip[i] > 0 && s.max_slip[i] < s.sliding_slip[i]))
            fail("max_slip" + at.str(), "needs 0 < max_slip < sliding_slip (" + std::to_string(s.sliding_slip[i]) + ")");
        if (!(s.sliding_force_N[i] > 0 && s.sliding_force_N[i] <= s.max_force_N[i]))
            fail("sliding_force_N" + at.str(),
                 "needs 0 < sliding_force_N <= max_force_N (" + std::to_string(s.max_force_N[i]) + ")");
        if (!(s.initial_slope_N[i] * s.max_slip[i] >= s.max_force_N[i]))
            fail("initial_slope_N" + at.str(), "must be at least max_force_N / max_slip = " +
                                                   std::to_string(s.max_force_N[i] / s.max_slip[i]) +
                                                   " (the slope at zero slip is steeper than the secant to the maximum)");
    }
    for (const auto& [name, y] : {std::pair("initial_slope_N", s.initial_slope_N), std::pair("max_force_N", s.max_force_N),
                                  std::pair("sliding_force_N", s.sliding_force_N)})
        if (!(y[0] < y[1] && y[1] <= 2 * y[0]))
            fail(name, "needs value[0] < value[1] <= 2 value[0] (a tyre's force grows with the load, degressively)");
    if (!(s.stiffness_N_per_m > 0)) fail("stiffness_N_per_m", "must be > 0");
    if (!(s.damping_N_s_per_m >= 0)) fail("damping_N_s_per_m", "must be >= 0");
    if (!(s.numerical_velocity_mps > 0)) fail("numerical_velocity_mps", "must be > 0");
}

}  // namespace forkbench

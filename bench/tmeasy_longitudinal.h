#pragma once
/// TMeasy's longitudinal tyre force (Rill, "TMeasy – a handling tyre model based on a
/// three-dimensional slip approach", and Rill, "First order tire dynamics", ECCOMAS 2006).
///
/// Steady state: the force F(s) against the longitudinal slip s = -v_sx / v_t (v_sx the
/// slip velocity of the wheel's material point at the contact along the road, v_t the
/// rolling speed r |Omega|; s > 0 drives, s < 0 brakes) is defined by five figures:
/// the initial slope dF0, the maximum F_M at s_M and the sliding force F_S from s_S on,
///   0 <= s <= s_M:   F = dF0 s / (1 + sigma (sigma + dF0 s_M / F_M - 2)),  sigma = s / s_M
///   s_M < s < s_S:   F = F_M - (F_M - F_S) sigma^2 (3 - 2 sigma),  sigma = (s - s_M) / (s_S - s_M)
///   s >= s_S:        F = F_S
/// and odd in s. The first branch has zero slope at s_M and reaches F_M there; the second
/// joins it and the sliding value with zero slope at both ends. dF0, F_M and F_S are given
/// at the payload Fz_N and at 2 Fz_N and follow the load on TMeasy's parabola
///   Y(Fz) = (Fz / Fz_N) [2 Y_N - Y_2N / 2 - (Y_N - Y_2N / 2) Fz / Fz_N],
/// held at its vertex beyond it (a heavier load never gives less force); s_M and s_S are
/// interpolated linearly between the two loads and held outside them.
///
/// First-order dynamics: the tread deflects by x_e with stiffness c_x and damping d_x, the
/// force on the tyre is F = c_x x_e + d_x dx_e/dt, and that force is the steady
/// characteristic at the slip of the deflected tread, linearised by its secant
/// f* = F(s) / s (Rill's derivation):
///   dx_e/dt = -(v* c_x x_e + f* v_sx) / (v* d_x + f*),  s = -v_sx / v*.
/// In steady rolling the force is F(s) and a slip step relaxes over the length
/// f* / c_x (dF0 / c_x at small slip). TMeasy regularises v* = r |Omega| + v_N; here
///   v* = r |Omega| + v_N tanh(|v_sx| / v_N),
/// the same for a rolling tyre (v_N << r |Omega|), but a tyre that neither rolls nor slips
/// has no slip velocity to regularise: at standstill the rate is -v_sx times a positive
/// factor while |c_x x_e| < F_S, so the tread sticks and a held truck does not creep
/// (TMeasy's own v_N lets it creep at v_N F / dF0); beyond F_S the locked tyre slides.
#include "bench/vehicle_spec.h"

namespace forkbench {

/// The characteristic's five figures at one load.
struct TmeasyCurve {
    double initialSlope_N = 0;  ///< dF0
    double maxForce_N = 0;      ///< F_M
    double maxSlip = 0;         ///< s_M
    double slidingForce_N = 0;  ///< F_S
    double slidingSlip = 0;     ///< s_S
};

/// The curve at a normal load Fz >= 0 (all forces 0 at Fz = 0).
TmeasyCurve calcTmeasyCurve(const TmeasyLongitudinalSpec& spec, double load_N);

/// Steady-state force F(s) [N], odd in s.
double calcTmeasyForce(const TmeasyCurve& curve, double slip);

/// The secant F(s) / s [N], dF0 at s = 0; even in s.
double calcTmeasySecant(const TmeasyCurve& curve, double slip);

/// The tread at one instant: its deflection rate and the force on the tyre.
struct TmeasyTread {
    double slip = 0;           ///< s = -v_sx / v*
    double rate_mps = 0;       ///< dx_e/dt
    double force_N = 0;        ///< c_x x_e + d_x dx_e/dt, along the road's forward tangent
};

/// The tread dynamics for deflection x_e, slip velocity v_sx and rolling speed
/// r |Omega| >= 0 under normal load Fz > 0.
TmeasyTread calcTmeasyTread(const TmeasyLongitudinalSpec& spec, double load_N, double deflection_m,
                            double slipVelocity_mps, double rollingSpeed_mps);

/// @throws InputError (prefixed by `where`) unless the figures make a characteristic:
/// Fz_N > 0; at each load 0 < s_M < s_S, 0 < F_S <= F_M and dF0 >= F_M / s_M (the
/// initial slope at least the secant to the maximum); each force figure degressive in
/// the load (Y_N < Y_2N <= 2 Y_N); c_x > 0, d_x >= 0, v_N > 0.
void validateTmeasyLongitudinal(const TmeasyLongitudinalSpec& spec, const std::string& where);

}  // namespace forkbench

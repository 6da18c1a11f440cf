#pragma once
/// A double-acting hydraulic cylinder held by a closed-centre valve (a tilt cylinder while the
/// operator does not tilt): the oil of both chambers is trapped, so each chamber's pressure is
/// a function of the extension alone, the exact law of a fluid of constant bulk modulus beta,
///   p_i(x) = p_i0 - beta ln(V_i(x) / V_i0),
///   V_cap(x) = V_cap0 + A_cap (x - x0),   V_rod(x) = V_rod0 - A_rod (x - x0),
/// x the extension beyond the retracted length (the distance between the attachment points
/// less L_0), A_cap the piston area, A_rod = A_cap - pi d^2 / 4 the annulus. The cylinder
/// pushes its ends apart with
///   F = A_cap max(p_cap, 0) - A_rod max(p_rod, 0) - c dx/dt
/// (a chamber cannot pull below 0 gauge: it cavitates). At the reference extension x0 the
/// push is F0, the static load the valve was closed on: the other chamber is at the precharge
/// (the valve's port pressure), the one that carries the load at what makes the net push F0.
/// Linearised, the column is a spring k = beta (A_cap^2 / V_cap0 + A_rod^2 / V_rod0), with
/// V_cap0 = V_dead + A_cap x0 and V_rod0 = V_dead + A_rod (stroke - x0).
///
/// Being algebraic in the positions (no state of its own), the column's stiffness is in the
/// linearised modes (modal_analysis.h perturbs positions and velocities only).
namespace forkbench {

struct HeldCylinderSpec {
    double bore_m = 0;                  ///< piston diameter
    double rod_m = 0;                   ///< rod diameter (< bore)
    double stroke_m = 0;
    double retracted_length_m = 0;      ///< L_0: attachment distance fully retracted
    double dead_volume_m3 = 0;          ///< per chamber at its end of stroke (hoses, valve block)
    double bulk_modulus_Pa = 0;         ///< beta, effective (oil, hoses, entrained air)
    double precharge_Pa = 0;            ///< the unloaded chamber's pressure, gauge
    double seal_damping_N_s_per_m = 0;  ///< c

    double capArea_m2() const;
    double rodArea_m2() const;
};

/// The chamber pressures at extension x of a cylinder closed at x0 on the push F0, and the
/// push (no seal damping).
struct HeldCylinderState {
    double capPressure_Pa = 0, rodPressure_Pa = 0, push_N = 0;
};
HeldCylinderState calcHeldCylinder(const HeldCylinderSpec& spec, double x0_m, double push0_N, double x_m);

/// The column's linear stiffness at x0 [N/m].
double calcHeldCylinderStiffness(const HeldCylinderSpec& spec, double x0_m);

}  // namespace forkbench

#pragma once
/// The lift cylinder's data and its valve as pure functions (hydraulic_circuit.h has the
/// column in the Simbody model): the valve's flow follows an orifice law from the command u
/// in [-1, 1]:
///   u > 0 (lift):  Q = u Q_max sqrt(max(0, p_s - p) / dp_N)
///   u < 0 (lower): Q = u Q_low sqrt(max(0, p) / dp_N)          (to the tank at 0 gauge)
///   u = 0 (held):  Q = 0, a leak-free column
/// (Q_low: the lowering section's own opening, sized for the lowering speed the load's own
/// pressure gives; Q_max when not given) plus the relief valve, Q_r = -K_r (p - p_relief) above p_relief. Pressures are gauge.
#include <vector>

namespace forkbench {

struct HydraulicCylinderSpec {
    double piston_area_m2 = 0;          ///< A
    double bulk_modulus_Pa = 0;         ///< beta, effective
    double dead_volume_m3 = 0;          ///< V_0: oil at zero extension (hoses, valve block)
    double retracted_length_m = 0;      ///< L_0: attachment distance at zero extension
    double seal_damping_N_s_per_m = 0;  ///< c
    double valve_flow_m3_per_s = 0;     ///< Q_max at full command and the nominal drop
    double lowering_flow_m3_per_s = 0;  ///< Q_low, the same for lowering (0: Q_max)
    double valve_nominal_drop_Pa = 0;   ///< dp_N
    double supply_pressure_Pa = 0;      ///< p_s (pump, gauge)
    double relief_pressure_Pa = 0;      ///< p_relief (gauge)
    double relief_gain_m3_per_s_Pa = 0; ///< K_r
};

/// A valve command history: linear between the points, held after the last, 0 before the
/// first.
struct ValveCommand {
    std::vector<double> time_s, command;  ///< command in [-1, 1]
    double at(double t) const;
};

/// The valve's flow into the column at pressure p and command u [m^3/s] (relief included).
double calcValveFlow(const HydraulicCylinderSpec& spec, double command, double pressure_Pa);

}  // namespace forkbench

#pragma once
/// The terms a calibration parameter can name, one table per kind of term. A row holds the
/// term's name in the parameter names (calibration_spec.h), its key in the vehicle file
/// (docs/data-format.md), its unit (written to calibration.json) and where its value lives
/// in a VehicleSpec. The parameter-name grammar, the initial values, apply and applyToJson
/// (parameter_map.h) all read these tables, so a new term is one new row.
#include "bench/vehicle_spec.h"

#include <string>

namespace forkbench {

/// A term of a contact's IMPACT law: contact.<axle>.<surface>.<name>.
struct ContactTerm {
    const char* name;
    const char* jsonKey;            ///< in tyre_contacts.<axle>.<surface> of the vehicle file
    const char* unit;
    double ContactLawSpec::*value;  ///< the field of the contact law
};

inline constexpr ContactTerm kContactTerms[] = {
    {"K", "stiffness_N_per_m_pow", "N/m^m", &ContactLawSpec::stiffness_N_per_m_pow},
    {"Cmax", "damping_max_N_s_per_m", "N s/m", &ContactLawSpec::damping_max_N_s_per_m},
    {"m", "exponent", "1", &ContactLawSpec::exponent},
    {"dmax", "full_damping_depth_m", "m", &ContactLawSpec::full_damping_depth_m},
};

/// A surface of an axle's contacts: its name is also its key in tyre_contacts.<axle>.
struct ContactSurface {
    const char* name;
    ContactLawSpec AxleContactSpec::*law;
};

inline constexpr ContactSurface kContactSurfaces[] = {
    {"ground", &AxleContactSpec::ground},
    {"obstacle", &AxleContactSpec::obstacle},
};

/// A term of the hub bushings of an axle: hub.<axle>.<name>, one component of a vector of
/// the bushing law.
struct HubTerm {
    const char* name;
    const char* jsonKey;             ///< the bushing's 3-vector in the vehicle file
    const char* unit;
    Vec3d BushingLawSpec::*vector;   ///< the vector of the bushing law
    int axis;                        ///< its component: 0 x, 1 y, 2 z
};

inline constexpr HubTerm kHubTerms[] = {
    {"Ktx", "stiffness_translation_N_per_m", "N/m", &BushingLawSpec::stiffness_translation_N_per_m, 0},
    {"Kty", "stiffness_translation_N_per_m", "N/m", &BushingLawSpec::stiffness_translation_N_per_m, 1},
    {"Ktz", "stiffness_translation_N_per_m", "N/m", &BushingLawSpec::stiffness_translation_N_per_m, 2},
    {"Ctx", "damping_translation_N_s_per_m", "N s/m", &BushingLawSpec::damping_translation_N_s_per_m, 0},
    {"Cty", "damping_translation_N_s_per_m", "N s/m", &BushingLawSpec::damping_translation_N_s_per_m, 1},
    {"Ctz", "damping_translation_N_s_per_m", "N s/m", &BushingLawSpec::damping_translation_N_s_per_m, 2},
    {"Krx", "stiffness_rotation_N_m_per_rad", "N m/rad", &BushingLawSpec::stiffness_rotation_N_m_per_rad, 0},
    {"Kry", "stiffness_rotation_N_m_per_rad", "N m/rad", &BushingLawSpec::stiffness_rotation_N_m_per_rad, 1},
    {"Krz", "stiffness_rotation_N_m_per_rad", "N m/rad", &BushingLawSpec::stiffness_rotation_N_m_per_rad, 2},
    {"Crx", "damping_rotation_N_m_s_per_rad", "N m s/rad", &BushingLawSpec::damping_rotation_N_m_s_per_rad, 0},
    {"Cry", "damping_rotation_N_m_s_per_rad", "N m s/rad", &BushingLawSpec::damping_rotation_N_m_s_per_rad, 1},
    {"Crz", "damping_rotation_N_m_s_per_rad", "N m s/rad", &BushingLawSpec::damping_rotation_N_m_s_per_rad, 2},
};

/// The row named `name` of a table above, or nullptr.
template <class Row, std::size_t N>
const Row* findTerm(const Row (&table)[N], const std::string& name) {
    for (const Row& row : table)
        if (name == row.name) return &row;
    return nullptr;
}

/// The names of a table's rows joined by '|' (for messages), e.g. "K|Cmax|m|dmax".
template <class Row, std::size_t N>
std::string termNames(const Row (&table)[N]) {
    std::string names;
    for (const Row& row : table) names += std::string(names.empty() ? "" : "|") + row.name;
    return names;
}

}  // namespace forkbench

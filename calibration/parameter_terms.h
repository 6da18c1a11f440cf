#pragma once
/// The terms a calibration parameter can name, one table per kind of term. A row holds the
/// term's name in the parameter names (calibration_spec.h), its key in the vehicle file
/// (docs/data-format.md), its unit (written to calibration.json) and where its value lives
/// in a VehicleSpec. The parameter-name grammar, the initial values, apply and applyToJson
/// (parameter_map.h) all read these tables, so a new term is one new row.
#include "bench/vehicle_spec.h"

#include <string>

namespace forkbench {

/// The law a contact term belongs to: the contact's normal law (IMPACT or TMeasy) or its
/// friction law (LuGre, TMeasy's longitudinal tread). A term of a law the contact does not use
/// is an error.
enum class ContactTermLaw { Impact, Tmeasy, Lugre, TmeasyLongitudinal };

/// A term of a contact law: contact.<axle>.<surface>.<name>.
struct ContactTerm {
    const char* name;
    ContactTermLaw law;
    const char* jsonObject;         ///< "" (a key of the contact itself) or its sub-object: "tmeasy", "lugre"
    const char* jsonKey;            ///< in tyre_contacts.<axle>.<surface>[.<jsonObject>] of the vehicle file
    const char* unit;
    double& (*value)(ContactLawSpec&);  ///< the field of the contact law
};

inline constexpr ContactTerm kContactTerms[] = {
    {"K", ContactTermLaw::Impact, "", "stiffness_N_per_m_pow", "N/m^m",
     [](ContactLawSpec& c) -> double& { return c.stiffness_N_per_m_pow; }},
    {"Cmax", ContactTermLaw::Impact, "", "damping_max_N_s_per_m", "N s/m",
     [](ContactLawSpec& c) -> double& { return c.damping_max_N_s_per_m; }},
    {"m", ContactTermLaw::Impact, "", "exponent", "1", [](ContactLawSpec& c) -> double& { return c.exponent; }},
    {"dmax", ContactTermLaw::Impact, "", "full_damping_depth_m", "m",
     [](ContactLawSpec& c) -> double& { return c.full_damping_depth_m; }},
    {"a1", ContactTermLaw::Tmeasy, "tmeasy", "a1_N_per_m", "N/m",
     [](ContactLawSpec& c) -> double& { return c.tmeasy.a1_N_per_m; }},
    {"a2", ContactTermLaw::Tmeasy, "tmeasy", "a2_N_per_m2", "N/m^2",
     [](ContactLawSpec& c) -> double& { return c.tmeasy.a2_N_per_m2; }},
    {"d", ContactTermLaw::Tmeasy, "tmeasy", "damping_N_s_per_m", "N s/m",
     [](ContactLawSpec& c) -> double& { return c.tmeasy.damping_N_s_per_m; }},
    {"sigma0", ContactTermLaw::Lugre, "lugre", "sigma0_per_m", "1/m",
     [](ContactLawSpec& c) -> double& { return c.lugre.sigma0_per_m; }},
    {"sigma1", ContactTermLaw::Lugre, "lugre", "sigma1_s_per_m", "s/m",
     [](ContactLawSpec& c) -> double& { return c.lugre.sigma1_s_per_m; }},
    {"sigma2", ContactTermLaw::Lugre, "lugre", "sigma2_s_per_m", "s/m",
     [](ContactLawSpec& c) -> double& { return c.lugre.sigma2_s_per_m; }},
    {"vs", ContactTermLaw::Lugre, "lugre", "stribeck_velocity_mps", "m/s",
     [](ContactLawSpec& c) -> double& { return c.lugre.stribeck_velocity_mps; }},
    // The tread's longitudinal stiffness and damping: with the slip characteristic they set
    // the patch's fore-aft spring, which couples pitch and surge at the contact line.
    {"cx", ContactTermLaw::TmeasyLongitudinal, "tmeasy_longitudinal", "stiffness_N_per_m", "N/m",
     [](ContactLawSpec& c) -> double& { return c.tmeasy_longitudinal.stiffness_N_per_m; }},
    {"dx", ContactTermLaw::TmeasyLongitudinal, "tmeasy_longitudinal", "damping_N_s_per_m", "N s/m",
     [](ContactLawSpec& c) -> double& { return c.tmeasy_longitudinal.damping_N_s_per_m; }},
};

/// A law-following name: the stiffness or damping term of whichever normal law the
/// contact uses, so one spec calibrates a vehicle on either law.
struct ContactAlias {
    const char* name;
    const char* impactTerm;
    const char* tmeasyTerm;
};

inline constexpr ContactAlias kContactAliases[] = {
    {"stiffness", "K", "a1"},
    {"damping", "Cmax", "d"},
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

/// A mass term: mass.<body>.<part>.<name> (a part's centre, vehicle frame) or
/// mass.<body>.<name> (a factor on the body's central inertia, bench/mass_balance.h).
struct MassTerm {
    const char* name;
    bool partTerm;                  ///< names a part (position) rather than a body (inertia scale)
    int axis;                       ///< position: 0 x, 2 z; scale: 0 roll (Ixx), 1 pitch (Iyy)
    const char* jsonKey;            ///< a scale's key on the body in the vehicle file
    const char* unit;
};

inline constexpr MassTerm kMassTerms[] = {
    {"x", true, 0, "", "m"},
    {"z", true, 2, "", "m"},
    {"Ixx_scale", false, 0, "Ixx_scale", "1"},
    {"Iyy_scale", false, 1, "Iyy_scale", "1"},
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

/// The contact terms of one law joined by '|', e.g. "a1|a2|d".
inline std::string contactTermNames(ContactTermLaw law) {
    std::string names;
    for (const ContactTerm& row : kContactTerms)
        if (row.law == law) names += std::string(names.empty() ? "" : "|") + row.name;
    return names;
}

/// The mass terms of a part (true) or of a body (false) joined by '|'.
inline std::string massTermNames(bool partTerm) {
    std::string names;
    for (const MassTerm& row : kMassTerms)
        if (row.partTerm == partTerm) names += std::string(names.empty() ? "" : "|") + row.name;
    return names;
}

}  // namespace forkbench

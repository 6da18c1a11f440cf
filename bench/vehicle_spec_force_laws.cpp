// The vehicle file's force laws: the bushings' and the tyre contacts' (normal and friction).
#include "bench/vehicle_spec_readers.h"

#include "bench/tmeasy_longitudinal.h"
#include "bench/tmeasy_vertical.h"
#include "common/errors.h"
#include "common/named_choice.h"

#include <stdexcept>

namespace forkbench {

std::string toString(BushingLawType law) {
    switch (law) {
    case BushingLawType::Linear: return "linear";
    case BushingLawType::DeadBand: return "dead_band";
    case BushingLawType::Progressive: return "progressive";
    case BushingLawType::Support: return "support";
    }
    throw std::logic_error("BushingLawType out of range");
}

std::string toString(NormalLaw law) {
    switch (law) {
    case NormalLaw::Impact: return "impact";
    case NormalLaw::Tmeasy: return "tmeasy";
    }
    throw std::logic_error("NormalLaw out of range");
}

std::string toString(FrictionLaw law) {
    switch (law) {
    case FrictionLaw::Coulomb: return "coulomb";
    case FrictionLaw::Lugre: return "lugre";
    case FrictionLaw::Tmeasy: return "tmeasy";
    }
    throw std::logic_error("FrictionLaw out of range");
}

namespace {

const double kBig = 1e12;

Vec3d readNonNegativeVec3(const JsonObject& o, const std::string& key) {
    const Vec3d a = o.getVec3(key, {0, 0, 0});
    for (int i = 0; i < 3; ++i)
        if (a[i] < 0)
            throw InputError(o.where(key) + "[" + std::to_string(i) + "]: value " + std::to_string(a[i]) +
                             " must not be negative");
    return a;
}

LugreFrictionSpec readLugreFriction(const JsonObject& o) {
    LugreFrictionSpec l;
    l.sigma0_per_m = o.getNumber("sigma0_per_m", 1.0, 1e7);
    l.sigma1_s_per_m = o.getNumber("sigma1_s_per_m", 0.0, 1e4);
    l.sigma2_s_per_m = o.getNumber("sigma2_s_per_m", 0.0, 10.0);
    l.stribeck_velocity_mps = o.getNumber("stribeck_velocity_mps", 1e-4, 100.0);
    l.stribeck_exponent = o.getNumber("stribeck_exponent", 0.5, 0.1, 4.0);
    o.allow("source");
    o.rejectUnknownKeys();
    return l;
}

/// A figure of TMeasy's characteristic at the payload and at twice it: a pair [Y_N, Y_2N].
void readLoadPair(const JsonObject& o, const std::string& key, double (&out)[2]) {
    const std::vector<double> v = o.getNumberArray(key);
    if (v.size() != 2)
        throw InputError(o.where(key) + ": needs two values, at the payload and at twice the payload (got " +
                         std::to_string(v.size()) + ")");
    out[0] = v[0];
    out[1] = v[1];
}

TmeasyLongitudinalSpec readTmeasyLongitudinal(const JsonObject& o) {
    TmeasyLongitudinalSpec t;
    t.payload_N = o.getPositive("payload_N");
    readLoadPair(o, "initial_slope_N", t.initial_slope_N);
    readLoadPair(o, "max_force_N", t.max_force_N);
    readLoadPair(o, "max_slip", t.max_slip);
    readLoadPair(o, "sliding_force_N", t.sliding_force_N);
    readLoadPair(o, "sliding_slip", t.sliding_slip);
    t.stiffness_N_per_m = o.getNumber("stiffness_N_per_m", 1e3, 1e10);
    t.damping_N_s_per_m = o.getNumber("damping_N_s_per_m", 0.0, 1e8);
    t.numerical_velocity_mps = o.getNumber("numerical_velocity_mps", 0.01, 1e-5, 1.0);
    validateTmeasyLongitudinal(t, o.where());
    o.allow("source");
    o.rejectUnknownKeys();
    return t;
}

/// The IMPACT law's K, m, Cmax and dmax from the contact object itself.
void readImpactNormalLaw(const JsonObject& o, ContactLawSpec& c) {
    c.stiffness_N_per_m_pow = o.getPositive("stiffness_N_per_m_pow");
    c.exponent = o.getNumber("exponent", 1.0, 3.0);
    c.damping_max_N_s_per_m = o.getNumber("damping_max_N_s_per_m", 0.0, kBig);
    c.full_damping_depth_m = o.getPositive("full_damping_depth_m");
}

/// The TMeasy law from the "tmeasy" object: the parabola's a1 and a2, the load-deflection
/// table or the two stiffnesses; and the damping.
void readTmeasyNormalLaw(const JsonObject& o, ContactLawSpec& c) {
    const JsonObject t = o.getObject("tmeasy");
    try {
        if (t.has("a1_N_per_m")) {  // the parabola itself (a calibrated vehicle file writes it)
            c.tmeasy.a1_N_per_m = t.getPositive("a1_N_per_m");
            c.tmeasy.a2_N_per_m2 = t.getNumber("a2_N_per_m2", 0.0, 1e300);
        } else if (t.has("load_deflection_table")) {
            const JsonObject table = t.getObject("load_deflection_table");
            c.tmeasy = fitTmeasyVertical(table.getNumberArray("deflection_m"), table.getNumberArray("load_N"));
            table.rejectUnknownKeys();
        } else {
            c.tmeasy = makeTmeasyVertical(t.getPositive("payload_N"), t.getPositive("stiffness_at_payload_N_per_m"),
                                          t.getPositive("stiffness_at_twice_payload_N_per_m"));
        }
    } catch (const InputError& e) {
        throw InputError(t.where() + ": " + e.what());
    }
    c.tmeasy.damping_N_s_per_m = t.getNumber("damping_N_s_per_m", 0.0, kBig);
    t.allow("payload_N");
    t.allow("source");
    t.rejectUnknownKeys();
}

}  // namespace

BushingSpec readBushing(const JsonObject& o) {
    BushingSpec b;
    b.name = o.getString("name");
    b.parent = o.getString("parent");
    b.child = o.getString("child");
    b.location_m = o.getVec3("location_m");
    b.law.law = getNamedChoice(o, "law",
                               {BushingLawType::Linear, BushingLawType::DeadBand, BushingLawType::Progressive,
                                BushingLawType::Support},
                               BushingLawType::Linear);
    b.law.stiffness_translation_N_per_m = readNonNegativeVec3(o, "stiffness_translation_N_per_m");
    b.law.damping_translation_N_s_per_m = readNonNegativeVec3(o, "damping_translation_N_s_per_m");
    b.law.stiffness_rotation_N_m_per_rad = readNonNegativeVec3(o, "stiffness_rotation_N_m_per_rad");
    b.law.damping_rotation_N_m_s_per_rad = readNonNegativeVec3(o, "damping_rotation_N_m_s_per_rad");
    b.law.gap_translation_m = readNonNegativeVec3(o, "gap_translation_m");
    b.law.gap_rotation_rad = readNonNegativeVec3(o, "gap_rotation_rad");
    b.law.progressive_reference_m = o.getNumber("progressive_reference_m", 0.0, 0.0, 1.0);
    b.law.friction_mu = o.getNumber("friction_mu", 0.0, 0.0, 3.0);
    b.law.friction_velocity_mps = o.getNumber("friction_velocity_mps", 0.01, 1e-5, 1.0);
    b.law.support_preload_N = o.getNumber("support_preload_N", 0.0, 0.0, 1e7);
    if (b.law.law == BushingLawType::Progressive && !(b.law.progressive_reference_m > 0))
        throw InputError(o.where("progressive_reference_m") + ": a progressive bushing needs a reference deflection > 0");
    b.load_name = o.getString("load_name", "");
    b.child_frame_load_name = o.getString("child_frame_load_name", "");
    o.allow("source");
    o.rejectUnknownKeys();
    return b;
}

ContactLawSpec readContactLaw(const JsonObject& o) {
    ContactLawSpec c;
    c.normal_law = getNamedChoice(o, "normal_law", {NormalLaw::Impact, NormalLaw::Tmeasy}, NormalLaw::Impact);
    switch (c.normal_law) {
    case NormalLaw::Impact: readImpactNormalLaw(o, c); break;
    case NormalLaw::Tmeasy: readTmeasyNormalLaw(o, c); break;
    }
    c.mu_static = o.getNumber("mu_static", 0.0, 3.0);
    c.mu_dynamic = o.getNumber("mu_dynamic", 0.0, 3.0);
    if (c.mu_dynamic > c.mu_static)
        throw InputError(o.where("mu_dynamic") + ": dynamic friction " + std::to_string(c.mu_dynamic) +
                         " is greater than static friction " + std::to_string(c.mu_static));
    c.friction_law =
        getNamedChoice(o, "friction_law", {FrictionLaw::Coulomb, FrictionLaw::Lugre, FrictionLaw::Tmeasy},
                       FrictionLaw::Coulomb);
    switch (c.friction_law) {
    case FrictionLaw::Tmeasy:
        c.tmeasy_longitudinal = readTmeasyLongitudinal(o.getObject("tmeasy_longitudinal"));
        [[fallthrough]];  // the side slip on the smooth Coulomb curve
    case FrictionLaw::Coulomb:
        c.stiction_velocity_mps = o.getPositive("stiction_velocity_mps");
        c.friction_velocity_mps = o.getPositive("friction_velocity_mps");
        if (c.friction_velocity_mps <= c.stiction_velocity_mps)
            throw InputError(o.where("friction_velocity_mps") + ": must be greater than stiction_velocity_mps (" +
                             std::to_string(c.stiction_velocity_mps) + ")");
        break;
    case FrictionLaw::Lugre:
        c.lugre = readLugreFriction(o.getObject("lugre"));
        // The bristles' steady deflection is g / sigma0: g must stay positive.
        if (!(c.mu_dynamic > 0)) throw InputError(o.where("mu_dynamic") + ": LuGre friction needs mu_dynamic > 0");
        o.allow("stiction_velocity_mps");
        o.allow("friction_velocity_mps");
        break;
    }
    o.allow("source");
    o.rejectUnknownKeys();
    return c;
}

}  // namespace forkbench

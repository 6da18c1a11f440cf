#include "bench/lugre_friction.h"

#include <cmath>

namespace forkbench {

using SimTK::Vec2;

double calcLugreStribeckCoefficient(const ContactLawSpec& law, double v) {
    const double r = std::abs(v) / law.lugre.stribeck_velocity_mps;
    return law.mu_dynamic + (law.mu_static - law.mu_dynamic) * std::exp(-std::pow(r, law.lugre.stribeck_exponent));
}

Vec2 calcLugreBristleRate(const ContactLawSpec& law, const Vec2& z, const Vec2& v) {
    const double speed = v.norm();
    return v - (law.lugre.sigma0_per_m * speed / calcLugreStribeckCoefficient(law, speed)) * z;
}

Vec2 calcLugreForcePerLoad(const ContactLawSpec& law, const Vec2& z, const Vec2& zRate, const Vec2& v) {
    const LugreFrictionSpec& p = law.lugre;
    return -(p.sigma0_per_m * z + p.sigma1_s_per_m * zRate + p.sigma2_s_per_m * v);
}

}  // namespace forkbench

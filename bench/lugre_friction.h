#pragma once
/// LuGre friction (Canudas de Wit, Olsson, Åström, Lischinsky 1995) in its load-normalised,
/// isotropic two-dimensional form, for the tyre tread on the road: the bristle deflection
/// z (a vector in the contact's tangent plane, [m]) is a state of the model,
///   dz/dt = v - sigma0 |v| z / g(|v|),   g(v) = mu_c + (mu_s - mu_c) exp(-(v / v_s)^delta),
///   F_t   = -Fn (sigma0 z + sigma1 dz/dt + sigma2 v),
/// with v the slip velocity of the tread in the tangent plane. Unlike the smooth Coulomb
/// curve (zero force at zero slip) it sticks: a held truck stands on a slope, and the
/// stick-slip transition comes from the bristle state instead of a velocity regularisation.
/// In steady sliding z = g v / (sigma0 |v|), so F_t = -Fn (g(|v|) + sigma2 |v|) v / |v|.
#include "bench/vehicle_spec.h"
#include "bench/simbody.h"

namespace forkbench {

/// g(|v|): the Stribeck curve of friction coefficient against slip speed.
double calcLugreStribeckCoefficient(const ContactLawSpec& law, double slipSpeed_mps);

/// dz/dt for bristle deflection z and tangential slip velocity v (tangent-plane
/// components, [m], [m/s]).
SimTK::Vec2 calcLugreBristleRate(const ContactLawSpec& law, const SimTK::Vec2& z_m, const SimTK::Vec2& slip_mps);

/// Friction force per unit normal load, -(sigma0 z + sigma1 dz/dt + sigma2 v) [-].
SimTK::Vec2 calcLugreForcePerLoad(const ContactLawSpec& law, const SimTK::Vec2& z_m, const SimTK::Vec2& zRate_mps,
                                  const SimTK::Vec2& slip_mps);

/// Off contact the tread springs back: the bristles relax to zero with this time constant [s]
/// (short against the time between contacts, long against the integrator's steps).
constexpr double kLugreRelaxationTime_s = 0.005;

}  // namespace forkbench

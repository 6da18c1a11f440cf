#pragma once
/// Static equilibrium on the ground: Newton on the generalised accelerations, globalised by
/// pseudo-transient continuation for the non-smooth elements (play, unilateral supports).
///
/// Unknowns are the elastic coordinates (coordinates.h) at zero velocity; the residual is
/// udot of the same mobilities. The Jacobian is finite-differenced (a few dozen
/// realizations), solved by rank-revealing least squares so directions without stiffness
/// (play, dead bands) stay put. An energy minimiser fails on this model and a settle run
/// leaves large residuals (the pitch mode is lightly damped).
#include "bench/forklift_model.h"

namespace forkbench {

struct EquilibriumResult {
    SimTK::State state;              ///< realized to Acceleration
    int iterations = 0;
    double maxResidual = 0;          ///< max |udot| over the unknowns [m/s^2 or rad/s^2]
};

/// @throws ComputationError if the iteration does not converge, naming the worst coordinate.
EquilibriumResult calcStaticEquilibrium(const ForkliftModel& model, double tolerance = 1e-7);

}  // namespace forkbench

#pragma once
/// Bounded nonlinear least squares, min_z 1/2 |r(z)|^2 with lower <= z <= upper, by Ceres
/// Solver's Levenberg-Marquardt trust region (the box kept by Ceres's projection onto the
/// bounds). Free of any simulation: r comes from a batch evaluator.
///
/// The Jacobian is a forward difference with step h in optimiser coordinates, its n columns
/// asked for as one batch (the evaluator runs them in parallel); a column whose step would
/// leave the box steps backward. With broydenUpdates k > 0 the k Jacobians after each
/// finite-difference one are secant (Broyden rank-one) updates from the points the solver
/// evaluated since, trial points it rejected included: one simulation per iteration instead
/// of n + 1. A convergence reached on a secant Jacobian is confirmed: the solver restarts
/// from its solution with finite differences there, and stops when such a run gains less
/// than restartTolerance of the cost or the iterations are spent. A failed point (ok = false) is a step Ceres rejects; a
/// failed Jacobian column is zero (that direction frozen for this iteration) and counted.
/// Deterministic: the batch's values do not depend on the order they finish in.
/// The stops are Ceres's convergence tests (function, parameter and gradient tolerance),
/// not an evaluation cap; maxIterations only bounds a run that does not converge, and is
/// reported as such.
#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct ResidualValue {
    bool ok = false;
    std::vector<double> residuals;
};

/// Evaluates a batch of points; returns their values in the order given. Thread-safe.
using ResidualBatchEvaluator = std::function<std::vector<ResidualValue>(const std::vector<std::vector<double>>& z)>;

struct LeastSquaresProblem {
    std::vector<double> lower, upper, start;
    std::size_t residualCount = 0;
    ResidualBatchEvaluator evaluate;
};

struct LeastSquaresSettings {
    double finiteDifferenceStep = 0.05;
    int maxIterations = 25;
    double functionTolerance = 1e-3;
    double parameterTolerance = 1e-3;
    double gradientTolerance = 1e-10;
    /// Secant Jacobians after each finite-difference one (0: every Jacobian by finite
    /// differences).
    int broydenUpdates = 0;
    /// A confirming restart that lowers the cost by less than this fraction ends the search.
    double restartTolerance = 0.01;
    /// Called after each iteration with a line for the progress output.
    std::function<void(const std::string&)> progress;
};

struct LeastSquaresOutcome {
    std::vector<double> best;         ///< the solution (Ceres returns its best accepted point)
    double initialCost = 0, finalCost = 0;  ///< 1/2 |r|^2
    int iterations = 0;
    int successfulSteps = 0;
    int jacobians = 0;                ///< formed by finite differences
    int secantJacobians = 0;          ///< formed by Broyden updates
    int restarts = 0;                 ///< confirmations of a convergence on a secant Jacobian
    int failedColumns = 0;
    bool converged = false;           ///< stopped on a convergence test
    std::string status;               ///< Ceres's own account
    /// The Jacobian at `best` (row-major, residualCount x n), from the last finite
    /// differences there when Ceres formed them, empty otherwise (a secant Jacobian never).
    std::vector<double> jacobianAtBest;
};

/// @throws ComputationError when the starting point fails or Ceres reports a failure.
LeastSquaresOutcome solveLeastSquares(const LeastSquaresProblem& problem, const LeastSquaresSettings& settings);

/// The forward-difference Jacobian at z (row-major, m x n), columns as one batch; r0 the
/// residuals at z. Failed columns are zero; their count in *failed. Used by the solver and,
/// at the solution, by the confidence intervals.
std::vector<double> finiteDifferenceJacobian(const LeastSquaresProblem& problem, const std::vector<double>& z,
                                             const std::vector<double>& r0, double h, int* failed);

}  // namespace forkbench

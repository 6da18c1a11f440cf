#include "calibration/confidence_intervals.h"
#include "calibration/least_squares.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

using namespace forkbench;

namespace {

/// The exponential decay y = a exp(-b t) sampled at t = 0, 0.1, ..., 2 with a = 2, b = 1.5
/// exactly: residuals r_k = a exp(-b t_k) - y_k vanish at (2, 1.5).
struct Decay {
    std::atomic<int> batches{0}, points{0};
    std::vector<ResidualValue> operator()(const std::vector<std::vector<double>>& z) {
        ++batches;
        std::vector<ResidualValue> out;
        for (const auto& p : z) {
            ++points;
            ResidualValue v{true, {}};
            for (int k = 0; k <= 20; ++k) {
                const double t = 0.1 * k;
                v.residuals.push_back(p[0] * std::exp(-p[1] * t) - 2.0 * std::exp(-1.5 * t));
            }
            out.push_back(v);
        }
        return out;
    }
};

LeastSquaresProblem decayProblem(Decay& d, std::vector<double> lower, std::vector<double> upper) {
    LeastSquaresProblem p;
    p.lower = std::move(lower);
    p.upper = std::move(upper);
    p.start = {1.0, 0.5};
    p.residualCount = 21;
    p.evaluate = [&d](const std::vector<std::vector<double>>& z) { return d(z); };
    return p;
}

}  // namespace

TEST(LeastSquares, ConvergesToTheExactFitWithFiniteDifferenceColumnsAsOneBatch) {
    Decay d;
    LeastSquaresSettings s;
    s.finiteDifferenceStep = 1e-6;
    s.functionTolerance = 1e-12;
    s.parameterTolerance = 1e-10;
    const LeastSquaresOutcome o = solveLeastSquares(decayProblem(d, {0, 0}, {5, 5}), s);
    EXPECT_TRUE(o.converged) << o.status;
    EXPECT_NEAR(o.best[0], 2.0, 1e-5);
    EXPECT_NEAR(o.best[1], 1.5, 1e-5);
    EXPECT_LT(o.finalCost, 1e-10);
    EXPECT_GT(o.jacobians, 0);
    // Each Jacobian is one batch of n = 2 points, each trial point a batch of one.
    EXPECT_EQ(d.points.load(), o.jacobians * 2 + (d.batches.load() - o.jacobians));
    EXPECT_EQ(o.jacobianAtBest.size(), 21u * 2u);
}

TEST(LeastSquares, SecantJacobiansReachTheSameFitWithFewerEvaluationsAndAFiniteDifferenceJacobianThere) {
    LeastSquaresSettings s;
    s.finiteDifferenceStep = 1e-6;
    s.functionTolerance = 1e-12;
    s.parameterTolerance = 1e-10;
    s.maxIterations = 200;
    Decay full, secant;
    const LeastSquaresOutcome f = solveLeastSquares(decayProblem(full, {0, 0}, {5, 5}), s);
    s.broydenUpdates = 1000;  // finite differences only at the start and to confirm the end
    const LeastSquaresOutcome b = solveLeastSquares(decayProblem(secant, {0, 0}, {5, 5}), s);
    EXPECT_TRUE(b.converged) << b.status;
    EXPECT_NEAR(b.best[0], 2.0, 1e-5);
    EXPECT_NEAR(b.best[1], 1.5, 1e-5);
    EXPECT_GT(b.secantJacobians, 0);
    // The start's Jacobian and the confirming one at the end, no others.
    EXPECT_EQ(b.jacobians, 1 + b.restarts);
    EXPECT_GE(b.restarts, 1);
    EXPECT_EQ(b.jacobianAtBest.size(), 21u * 2u);  // the intervals get finite differences, not a secant
    EXPECT_LT(secant.points.load(), full.points.load());
    // Every point is a simulation: the secant Jacobians cost none.
    EXPECT_EQ(secant.points.load(), b.jacobians * 2 + (secant.batches.load() - b.jacobians));
}

TEST(LeastSquares, KeepsTheBoundsAndStopsOnTheBoundWhenTheOptimumLiesOutside) {
    Decay d;
    LeastSquaresSettings s;
    s.finiteDifferenceStep = 1e-6;
    // b is capped at 1.2 below its exact 1.5: the constrained optimum has b on the bound.
    const LeastSquaresOutcome o = solveLeastSquares(decayProblem(d, {0, 0}, {5, 1.2}), s);
    EXPECT_LE(o.best[1], 1.2);
    EXPECT_NEAR(o.best[1], 1.2, 1e-6);
    EXPECT_GT(o.finalCost, 0.0);
}

TEST(LeastSquares, AFailingStartIsAComputationError) {
    LeastSquaresProblem p;
    p.lower = {0};
    p.upper = {1};
    p.start = {0.5};
    p.residualCount = 1;
    p.evaluate = [](const std::vector<std::vector<double>>& z) { return std::vector<ResidualValue>(z.size()); };
    EXPECT_THROW(solveLeastSquares(p, {}), ComputationError);
}

TEST(ConfidenceIntervals, LinearModelGivesTheTextbookStandardErrors) {
    // Straight line y = c0 + c1 t at t = -1, 0, 1 with unit weights and noise sigma = 0.1:
    // Cov = sigma^2 (J^T J)^-1 with J^T J = diag(3, 2): se(c0) = 0.1 / sqrt(3), se(c1) = 0.1 / sqrt(2).
    const std::vector<double> J{1, -1, 1, 0, 1, 1};
    const std::vector<ParameterInterval> ci =
        calcConfidenceIntervals(J, 3, {0.1, 0.1, 0.1}, {0.0, 0.0}, {-10, -10}, {10, 10});
    EXPECT_NEAR(ci[0].standardError_z, 0.1 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(ci[1].standardError_z, 0.1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(ci[1].upper_z, 1.96 * 0.1 / std::sqrt(2.0), 1e-12);
    EXPECT_TRUE(ci[0].identified);
}

TEST(ConfidenceIntervals, AParameterTheResidualsDoNotSeeIsNotFixed) {
    // The second column is zero: no data constrain that parameter.
    const std::vector<double> J{1, 0, 2, 0, 3, 0};
    const std::vector<ParameterInterval> ci =
        calcConfidenceIntervals(J, 3, {0.1, 0.1, 0.1}, {0.0, 0.0}, {-1, -1}, {1, 1});
    EXPECT_TRUE(ci[0].identified);
    EXPECT_FALSE(ci[1].identified);
    EXPECT_FALSE(std::isfinite(ci[1].standardError_z));
    EXPECT_EQ(ci[1].lower_z, -1.0);
    EXPECT_EQ(ci[1].upper_z, 1.0);
}

TEST(ConfidenceIntervals, SandwichWithUnequalNoiseMatchesTheHandFormula) {
    // One parameter, J = (1, 1), noise (0.1, 0.3): the unweighted estimate is the mean of the
    // two, whose variance is (0.01 + 0.09) / 4 = 0.025.
    const std::vector<ParameterInterval> ci = calcConfidenceIntervals({1, 1}, 2, {0.1, 0.3}, {0.0}, {-5}, {5});
    EXPECT_NEAR(ci[0].standardError_z, std::sqrt(0.025), 1e-12);
}

TEST(ConfidenceIntervals, MisfitRatioComparesTheResidualWithTheNoise) {
    // Residuals twice their noise: ratio 4; a residual without noise is left out.
    EXPECT_NEAR(calcMisfitRatio({0.2, -0.4, 5.0}, {0.1, 0.2, 0.0}), 4.0, 1e-12);
    EXPECT_EQ(calcMisfitRatio({1.0}, {0.0}), 0.0);
}

#pragma once
/// One interface over the optimisers the calibration offers, free of any simulation:
/// minimise f(z) subject to c_i(z) <= 0 and lower <= z <= upper.
///
///   cobyla  NLopt LN_COBYLA (derivative free; one point at a time).
///   auglag  NLopt AUGLAG (augmented Lagrangian for the constraints) around LD_MMA, with
///           forward-difference gradients evaluated as one parallel batch of n + 1 points.
///   ipopt   Ipopt (interior point, limited-memory Hessian) with the same finite-difference
///           gradients and constraint Jacobian: Debian's Ipopt 3.11 has no automatic
///           finite-difference gradient of the objective.
///   isres   Improved stochastic ranking evolution strategy (Runarsson and Yao 2005),
///           implemented here so that each generation is one parallel batch (NLopt's
///           GN_ISRES evaluates its population one point at a time through the callback).
///   mlsl    Multi-level single linkage (Rinnooy Kan and Timmer 1987) multistart: a
///           low-discrepancy sample evaluated as one parallel batch, then NLopt COBYLA local
///           searches from the best sample points that have no better sample point within the
///           critical distance, run in parallel. NLopt's own MLSL accepts no nonlinear
///           constraints.
/// Every method is deterministic: a fixed seed for the stochastic ones, and parallel
/// batches whose values do not depend on the order they finish in. Each keeps the best
/// point it saw (feasible before infeasible, then the lower objective, or the smaller
/// violation): NLopt COBYLA can report success at an infeasible point or return its last
/// point rather than its best.
#include "calibration/calibration_settings.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace forkbench {

struct PointValue {
    double objective = 0;
    std::vector<double> constraints;  ///< feasible when every one is <= 0

    bool feasible() const;
    double maxViolation() const;
};

/// True when `a` ranks strictly better than `b` (see above); ties keep the earlier point.
bool isBetter(const PointValue& a, const PointValue& b);

/// Evaluates a batch of points of one stream (stream 0: the main sequence; MLSL's local
/// searches use 1, 2, ...). Must be thread-safe for different streams. May run the points
/// in parallel; returns their values in the order given.
using BatchEvaluator = std::function<std::vector<PointValue>(int stream, const std::vector<std::vector<double>>& points)>;

struct OptimizerProblem {
    std::vector<double> lower, upper, start;
    int constraintCount = 0;
    BatchEvaluator evaluate;
    int jobs = 1;  ///< threads available to run MLSL's local searches at once
};

/// Defaults: calibration_settings.h.
struct OptimizerSettings {
    int maxEvaluations = kCalibrationSettings.maxEvaluations;  ///< points requested, over all streams
    double initialStep = kCalibrationSettings.initialStep;
    double xTolerance = kCalibrationSettings.xTolerance;
    double finiteDifferenceStep = kCalibrationSettings.finiteDifferenceStep;
    /// Stop once a feasible point reaches an objective at or below this (-inf: never).
    double stopValue = -1e300;
    int population = 0;              ///< ISRES; 0: isresPopulationPerUnknown (n + 1)
    int multistartSamples = 0;       ///< MLSL; 0: multistartSamplesPerUnknown (n + 1)
    int multistartStarts = kCalibrationSettings.multistartStarts;
    std::uint64_t seed = kCalibrationSettings.seed;
};

struct OptimizerOutcome {
    std::vector<double> returned;    ///< the point the algorithm returned
    std::vector<double> best;        ///< the best point seen (isBetter)
    PointValue bestValue;
    int evaluations = 0;             ///< points requested
    int bestStream = 0;
    long bestStep = 0;
    /// The algorithm's own account: "xtol reached", "max evaluations", "stop value", ...
    std::string status;
    bool converged = false;          ///< stopped on its own convergence or the stop value
};

class Optimizer {
public:
    virtual ~Optimizer() = default;
    virtual std::string name() const = 0;
    /// @throws ComputationError for a failure of the algorithm (the translated NLopt or
    /// Ipopt error), or whatever the evaluator throws.
    virtual OptimizerOutcome minimize(const OptimizerProblem& problem, const OptimizerSettings& settings) const = 0;
};

/// cobyla, auglag, isres, mlsl, ipopt. @throws InputError naming the algorithm otherwise.
std::unique_ptr<Optimizer> makeOptimizer(const std::string& algorithm);

std::vector<std::string> optimizerNames();

}  // namespace forkbench

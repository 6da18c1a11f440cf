#include "calibration/least_squares.h"

#include "common/errors.h"

#include <ceres/ceres.h>

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

namespace forkbench {

std::vector<double> finiteDifferenceJacobian(const LeastSquaresProblem& problem, const std::vector<double>& z,
                                             const std::vector<double>& r0, double h, int* failed) {
    const std::size_t n = z.size(), m = r0.size();
    std::vector<std::vector<double>> points;
    std::vector<double> steps;
    for (std::size_t j = 0; j < n; ++j) {
        // Forward, or backward where the upper bound is nearer than h.
        const double step = z[j] + h <= problem.upper[j] ? h : -h;
        std::vector<double> p = z;
        p[j] += step;
        points.push_back(std::move(p));
        steps.push_back(step);
    }
    const std::vector<ResidualValue> values = problem.evaluate(points);
    std::vector<double> jac(m * n, 0.0);
    int bad = 0;
    for (std::size_t j = 0; j < n; ++j) {
        if (!values[j].ok || values[j].residuals.size() != m) {
            ++bad;
            continue;
        }
        for (std::size_t i = 0; i < m; ++i) jac[i * n + j] = (values[j].residuals[i] - r0[i]) / steps[j];
    }
    if (failed) *failed = bad;
    return jac;
}

namespace {

/// The residual function Ceres sees: values and Jacobians from the batch evaluator, each
/// point's values kept so that Ceres asking for the Jacobian at an accepted point reuses
/// the residuals it already has.
class SimulatedResiduals final : public ceres::CostFunction {
public:
    SimulatedResiduals(const LeastSquaresProblem& problem, const LeastSquaresSettings& settings)
        : problem_(problem), settings_(settings) {
        set_num_residuals(static_cast<int>(problem.residualCount));
        mutable_parameter_block_sizes()->push_back(static_cast<int>(problem.start.size()));
    }

    bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
        const std::size_t n = problem_.start.size(), m = problem_.residualCount;
        const std::vector<double> z(parameters[0], parameters[0] + n);
        const ResidualValue value = valueAt(z);
        if (!value.ok || value.residuals.size() != m) return false;  // Ceres rejects the step
        std::copy(value.residuals.begin(), value.residuals.end(), residuals);
        if (jacobians && jacobians[0]) {
            // Ceres asks for the Jacobian at an accepted point more than once: the finite
            // differences are simulations, so each point's are formed once.
            std::vector<double> jac = jacobianAt(z);
            if (jac.empty()) {
                int failed = 0;
                jac = finiteDifferenceJacobian(problem_, z, value.residuals, settings_.finiteDifferenceStep, &failed);
                std::lock_guard<std::mutex> lock(mutex_);
                jacobians_[z] = jac;
                ++jacobianCount_;
                failedColumns_ += failed;
            }
            std::copy(jac.begin(), jac.end(), jacobians[0]);
        }
        return true;
    }

    ResidualValue valueAt(const std::vector<double>& z) const {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = values_.find(z);
            if (it != values_.end()) return it->second;
        }
        const ResidualValue v = problem_.evaluate({z}).at(0);
        std::lock_guard<std::mutex> lock(mutex_);
        values_[z] = v;
        return v;
    }

    std::vector<double> jacobianAt(const std::vector<double>& z) const {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = jacobians_.find(z);
        return it == jacobians_.end() ? std::vector<double>() : it->second;
    }
    int jacobianCount() const { return jacobianCount_; }
    int failedColumns() const { return failedColumns_; }

private:
    const LeastSquaresProblem& problem_;
    const LeastSquaresSettings& settings_;
    mutable std::mutex mutex_;
    mutable std::map<std::vector<double>, ResidualValue> values_;
    mutable std::map<std::vector<double>, std::vector<double>> jacobians_;
    mutable int jacobianCount_ = 0, failedColumns_ = 0;
};

/// One progress line per iteration: cost, its change, the step.
class ProgressCallback final : public ceres::IterationCallback {
public:
    explicit ProgressCallback(const LeastSquaresSettings& s) : settings_(s) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
        if (settings_.progress) {
            std::ostringstream line;
            line.precision(4);
            line << "least squares: iteration " << it.iteration << ", cost " << it.cost << (it.step_is_successful ? "" : " (step rejected)")
                 << ", step " << it.step_norm << ", trust radius " << it.trust_region_radius;
            settings_.progress(line.str());
        }
        return ceres::SOLVER_CONTINUE;
    }

private:
    const LeastSquaresSettings& settings_;
};

}  // namespace

LeastSquaresOutcome solveLeastSquares(const LeastSquaresProblem& problem, const LeastSquaresSettings& settings) {
    const std::size_t n = problem.start.size();
    if (problem.lower.size() != n || problem.upper.size() != n || problem.residualCount == 0)
        throw ComputationError("least squares: the bounds, the start and the residual count do not match");
    std::vector<double> z = problem.start;
    auto* cost = new SimulatedResiduals(problem, settings);  // owned by the ceres::Problem
    const ResidualValue start = cost->valueAt(z);
    if (!start.ok) {
        delete cost;
        throw ComputationError("least squares: the starting point fails");
    }
    ceres::Problem lsq;
    lsq.AddResidualBlock(cost, nullptr, z.data());
    for (std::size_t j = 0; j < n; ++j) {
        lsq.SetParameterLowerBound(z.data(), static_cast<int>(j), problem.lower[j]);
        lsq.SetParameterUpperBound(z.data(), static_cast<int>(j), problem.upper[j]);
    }
    ceres::Solver::Options options;
    options.minimizer_type = ceres::TRUST_REGION;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = settings.maxIterations;
    options.function_tolerance = settings.functionTolerance;
    options.parameter_tolerance = settings.parameterTolerance;
    options.gradient_tolerance = settings.gradientTolerance;
    options.num_threads = 1;  // the parallelism is in the Jacobian's simulations
    // No projected line search on the bounded problem: it asks for the gradient at every
    // trial point, i.e. a whole finite-difference Jacobian (a simulation per unknown) at
    // points it then leaves. On the bundled record calibration 22 of 50 Jacobians went to such
    // points, for little progress. Without it a step is clipped to the bounds
    // (ceres::ParameterBlock::Plus) and judged by the trust region as any other.
    options.max_num_line_search_step_size_iterations = 0;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    ProgressCallback progress(settings);
    options.callbacks.push_back(&progress);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &lsq, &summary);

    LeastSquaresOutcome out;
    if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE)
        throw ComputationError("least squares: Ceres failed: " + summary.message);
    out.best = z;
    out.initialCost = summary.initial_cost;
    out.finalCost = summary.final_cost;
    out.iterations = static_cast<int>(summary.iterations.size()) - 1;
    out.successfulSteps = summary.num_successful_steps;
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.status = std::string(out.converged ? "converged: " : "not converged: ") + summary.message;
    out.jacobianAtBest = cost->jacobianAt(z);
    out.jacobians = cost->jacobianCount();
    out.failedColumns = cost->failedColumns();
    return out;
}

}  // namespace forkbench

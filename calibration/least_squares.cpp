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

/// J += (y - J s) s^T / (s^T s): Broyden's rank-one update, after which J s = y exactly
/// and J is unchanged on every direction orthogonal to s.
void broydenUpdate(std::vector<double>& J, std::size_t m, const std::vector<double>& s, const std::vector<double>& y) {
    const std::size_t n = s.size();
    double ss = 0;
    for (double v : s) ss += v * v;
    if (!(ss > 0)) return;
    for (std::size_t i = 0; i < m; ++i) {
        double Js = 0;
        for (std::size_t j = 0; j < n; ++j) Js += J[i * n + j] * s[j];
        const double f = (y[i] - Js) / ss;
        for (std::size_t j = 0; j < n; ++j) J[i * n + j] += f * s[j];
    }
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
    return d;
}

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
            const std::vector<double> jac = jacobianFor(z, value.residuals);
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
        if (v.ok && v.residuals.size() == problem_.residualCount) since_.push_back(z);
        return v;
    }

    /// The finite-difference Jacobian formed at z, or empty.
    std::vector<double> finiteDifferenceJacobianAt(const std::vector<double>& z) const {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = fdJacobians_.find(z);
        return it == fdJacobians_.end() ? std::vector<double>() : it->second;
    }
    /// The next Jacobian asked for at a point without one is formed by finite differences.
    void refreshNext() const {
        std::lock_guard<std::mutex> lock(mutex_);
        secantsSinceRefresh_ = settings_.broydenUpdates;
        jacobians_ = fdJacobians_;  // a secant Jacobian is not reused at its point either
    }
    int jacobianCount() const { return jacobianCount_; }
    int secantCount() const { return secantCount_; }
    int failedColumns() const { return failedColumns_; }

private:
    /// Ceres asks for the Jacobian at an accepted point more than once: the finite
    /// differences are simulations, so each point's are formed once.
    std::vector<double> jacobianFor(const std::vector<double>& z, const std::vector<double>& r) const {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = jacobians_.find(z);
            if (it != jacobians_.end()) return it->second;
        }
        std::vector<double> jac;
        if (!baseJ_.empty() && secantsSinceRefresh_ < settings_.broydenUpdates) {
            // Every point tried from the base since its Jacobian is a secant through the
            // base: the rejected trial points first, the accepted point z last, so that the
            // updated J reproduces the step to z exactly.
            std::lock_guard<std::mutex> lock(mutex_);
            jac = baseJ_;
            const std::size_t m = problem_.residualCount;
            for (const std::vector<double>& p : since_)
                if (p != z) broydenUpdate(jac, m, difference(p, baseZ_), difference(values_.at(p).residuals, baseR_));
            broydenUpdate(jac, m, difference(z, baseZ_), difference(r, baseR_));
            ++secantsSinceRefresh_;
            ++secantCount_;
        } else {
            int failed = 0;
            jac = finiteDifferenceJacobian(problem_, z, r, settings_.finiteDifferenceStep, &failed);
            std::lock_guard<std::mutex> lock(mutex_);
            fdJacobians_[z] = jac;
            ++jacobianCount_;
            failedColumns_ += failed;
            secantsSinceRefresh_ = 0;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        jacobians_[z] = jac;
        baseJ_ = jac;
        baseZ_ = z;
        baseR_ = r;
        since_.clear();
        return jac;
    }

    const LeastSquaresProblem& problem_;
    const LeastSquaresSettings& settings_;
    mutable std::mutex mutex_;
    mutable std::map<std::vector<double>, ResidualValue> values_;
    mutable std::map<std::vector<double>, std::vector<double>> jacobians_, fdJacobians_;
    // The Jacobian last formed (the solver's current point), and the points evaluated since.
    mutable std::vector<double> baseZ_, baseR_, baseJ_;
    mutable std::vector<std::vector<double>> since_;
    mutable int secantsSinceRefresh_ = 0;
    mutable int jacobianCount_ = 0, secantCount_ = 0, failedColumns_ = 0;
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
    SimulatedResiduals cost(problem, settings);
    const ResidualValue start = cost.valueAt(z);
    if (!start.ok) throw ComputationError("least squares: the starting point fails");
    ceres::Solver::Options options;
    options.minimizer_type = ceres::TRUST_REGION;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options.linear_solver_type = ceres::DENSE_QR;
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

    LeastSquaresOutcome out;
    int iterationsLeft = settings.maxIterations;
    for (;;) {
        ceres::Problem::Options po;
        po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
        ceres::Problem lsq(po);
        lsq.AddResidualBlock(&cost, nullptr, z.data());
        for (std::size_t j = 0; j < n; ++j) {
            lsq.SetParameterLowerBound(z.data(), static_cast<int>(j), problem.lower[j]);
            lsq.SetParameterUpperBound(z.data(), static_cast<int>(j), problem.upper[j]);
        }
        options.max_num_iterations = std::max(iterationsLeft, 0);
        const double costBefore = out.finalCost;  // the last run's, read only for a restart
        ceres::Solver::Summary summary;
        ceres::Solve(options, &lsq, &summary);
        if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE)
            throw ComputationError("least squares: Ceres failed: " + summary.message);
        const int iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
        iterationsLeft -= iterations;
        out.iterations += iterations;
        out.successfulSteps += summary.num_successful_steps;
        if (out.restarts == 0) out.initialCost = summary.initial_cost;
        out.finalCost = summary.final_cost;
        out.converged = summary.termination_type == ceres::CONVERGENCE;
        out.status = std::string(out.converged ? "converged: " : "not converged: ") + summary.message;
        // Done when not converged (iterations spent), when converged on finite differences
        // at the solution, or when a confirming run gained less than the restart tolerance.
        if (!out.converged || !cost.finiteDifferenceJacobianAt(z).empty() || iterationsLeft <= 0) break;
        if (out.restarts > 0 && costBefore - out.finalCost < settings.restartTolerance * costBefore) break;
        // The restart goes on from the trust region of the last run's last accepted step: a
        // fresh one (Ceres's 1e4) is only shrunk back by rejected steps, a simulation each,
        // and the radius after the rejections that ended the run is too small to move on.
        for (auto it = summary.iterations.rbegin(); it != summary.iterations.rend(); ++it)
            if (it->iteration > 0 && it->step_is_successful) {
                options.initial_trust_region_radius = it->trust_region_radius;
                break;
            }
        cost.refreshNext();
        ++out.restarts;
        if (settings.progress)
            settings.progress("least squares: converged on a secant Jacobian; confirming with finite differences there");
    }
    out.best = z;
    out.jacobianAtBest = cost.finiteDifferenceJacobianAt(z);
    out.jacobians = cost.jacobianCount();
    out.secantJacobians = cost.secantCount();
    out.failedColumns = cost.failedColumns();
    if (out.restarts > 0)
        out.status += " (the last of " + std::to_string(out.restarts + 1) + " runs; " + std::to_string(out.iterations) +
                      " iterations in all)";
    return out;
}

}  // namespace forkbench

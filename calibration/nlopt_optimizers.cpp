/// cobyla and auglag on NLopt's C++ API.
#include "calibration/optimizer_support.h"
#include "common/errors.h"

#include <nlopt.hpp>

namespace forkbench {

namespace {

struct NloptContext {
    TrackedEvaluator* tracker = nullptr;
    CallbackGuard guard;
    const OptimizerProblem* problem = nullptr;
    double h = 0.05;
    /// The finite-difference batch of the last point whose gradient was asked for.
    std::vector<double> fdPoint;
    FiniteDifference fd;

    void ensureGradient(const std::vector<double>& x) {
        if (!fdPoint.empty() && fdPoint == x) return;
        fd = calcFiniteDifference(*tracker, x, problem->lower, problem->upper, h);
        fdPoint = x;
    }
};

/// Stops NLopt from inside a callback once the guard recorded a reason.
void stopIfNeeded(NloptContext& c, bool ok) {
    if (!ok || c.tracker->stopValueReached()) throw nlopt::forced_stop();
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    auto& c = *static_cast<NloptContext*>(data);
    double f = HUGE_VAL;
    const bool ok = c.guard.run([&] {
        if (!grad.empty()) {
            c.ensureGradient(x);
            f = c.fd.value.objective;
            grad = c.fd.gradient;
        } else {
            f = c.tracker->evaluate(x).objective;
        }
    });
    stopIfNeeded(c, ok);
    return f;
}

void constraints(unsigned m, double* result, unsigned n, const double* xp, double* grad, void* data) {
    auto& c = *static_cast<NloptContext*>(data);
    const std::vector<double> x(xp, xp + n);
    const bool ok = c.guard.run([&] {
        const PointValue v = grad ? (c.ensureGradient(x), c.fd.value) : c.tracker->evaluate(x);
        for (unsigned i = 0; i < m; ++i) result[i] = v.constraints.at(i);
        if (grad)
            for (unsigned i = 0; i < m; ++i)
                for (unsigned j = 0; j < n; ++j) grad[i * n + j] = c.fd.jacobian[i][j];
    });
    if (!ok) {
        for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
        throw nlopt::forced_stop();
    }
}

/// Runs a configured nlopt::opt and translates how it ended.
OptimizerOutcome runNlopt(nlopt::opt& opt, NloptContext& c, const std::vector<double>& start) {
    std::vector<double> x = start;
    double f = 0;
    TranslatedStatus st;
    try {
        st = translateNloptResult(static_cast<int>(opt.optimize(x, f)));
    } catch (const std::exception& e) {
        st = translateNloptException(e);
    }
    c.guard.rethrow();  // an evaluation error (e.g. an InputError) ends the calibration
    if (c.guard.budgetExhausted) st = {"maximum evaluations reached", false, false};
    else if (c.tracker->stopValueReached()) st = {"stop value reached at a feasible point", true, false};
    else if (st.failure && !c.tracker->hasBest()) throw ComputationError("NLopt: " + st.status);
    return c.tracker->outcome(x, st.status, st.converged);
}

class CobylaOptimizer : public Optimizer {
public:
    std::string name() const override { return "cobyla"; }
    OptimizerOutcome minimize(const OptimizerProblem& p, const OptimizerSettings& s) const override {
        return runCobyla(p, s, 0, s.maxEvaluations, p.start, s.initialStep);
    }
};

class AuglagOptimizer : public Optimizer {
public:
    std::string name() const override { return "auglag"; }
    OptimizerOutcome minimize(const OptimizerProblem& p, const OptimizerSettings& s) const override {
        const unsigned n = static_cast<unsigned>(p.start.size());
        TrackedEvaluator tracker(p, 0, s.maxEvaluations, s.stopValue);
        NloptContext c;
        c.tracker = &tracker;
        c.problem = &p;
        c.h = s.finiteDifferenceStep;
        nlopt::opt local(nlopt::LD_MMA, n);
        local.set_xtol_abs(s.xTolerance);
        local.set_ftol_rel(kCalibrationSettings.nloptRelativeObjectiveTolerance);
        nlopt::opt opt(nlopt::AUGLAG, n);
        opt.set_local_optimizer(local);
        opt.set_lower_bounds(p.lower);
        opt.set_upper_bounds(p.upper);
        opt.set_min_objective(objective, &c);
        opt.add_inequality_mconstraint(constraints, &c, std::vector<double>(p.constraintCount, 0.0));
        opt.set_xtol_abs(s.xTolerance);
        opt.set_ftol_rel(kCalibrationSettings.nloptRelativeObjectiveTolerance);
        return runNlopt(opt, c, clampToBox(p.start, p.lower, p.upper));
    }
};

}  // namespace

OptimizerOutcome runCobyla(const OptimizerProblem& p, const OptimizerSettings& s, int stream, int budget,
                           const std::vector<double>& start, double initialStep) {
    const unsigned n = static_cast<unsigned>(start.size());
    TrackedEvaluator tracker(p, stream, budget, s.stopValue);
    NloptContext c;
    c.tracker = &tracker;
    c.problem = &p;
    nlopt::opt opt(nlopt::LN_COBYLA, n);
    opt.set_lower_bounds(p.lower);
    opt.set_upper_bounds(p.upper);
    opt.set_min_objective(objective, &c);
    opt.add_inequality_mconstraint(constraints, &c, std::vector<double>(p.constraintCount, 0.0));
    opt.set_xtol_abs(s.xTolerance);
    opt.set_initial_step(initialStep);
    return runNlopt(opt, c, clampToBox(start, p.lower, p.upper));
}

std::unique_ptr<Optimizer> makeCobylaOptimizer() { return std::make_unique<CobylaOptimizer>(); }
std::unique_ptr<Optimizer> makeAuglagOptimizer() { return std::make_unique<AuglagOptimizer>(); }

}  // namespace forkbench

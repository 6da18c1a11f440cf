/// ipopt: Ipopt's interior-point method with a limited-memory Hessian, fed forward-difference
/// gradients and constraint Jacobians computed here as one parallel batch per point
/// (Debian's Ipopt 3.11 cannot finite-difference the objective itself).
#include "calibration/optimizer_support.h"
#include "common/errors.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

namespace forkbench {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class FiniteDifferenceNlp : public Ipopt::TNLP {
public:
    FiniteDifferenceNlp(const OptimizerProblem& p, const OptimizerSettings& s, TrackedEvaluator& tracker)
        : p_(p), s_(s), tracker_(tracker) {}

    bool get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzHess, IndexStyleEnum& style) override {
        n = static_cast<Index>(p_.start.size());
        m = p_.constraintCount;
        nnzJac = n * m;
        nnzHess = 0;
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
        for (Index i = 0; i < n; ++i) {
            xl[i] = p_.lower[i];
            xu[i] = p_.upper[i];
        }
        for (Index i = 0; i < m; ++i) {
            gl[i] = -1e19;  // Ipopt's minus infinity (nlp_lower_bound_inf)
            gu[i] = 0.0;
        }
        return true;
    }
    bool get_starting_point(Index n, bool initX, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
        const std::vector<double> x0 = clampToBox(p_.start, p_.lower, p_.upper);
        if (initX)
            for (Index i = 0; i < n; ++i) x[i] = x0[i];
        return true;
    }
    bool eval_f(Index n, const Number* x, bool, Number& f) override {
        return guard.run([&] { f = value(n, x).objective; });
    }
    bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
        return guard.run([&] {
            const FiniteDifference& fd = gradient(n, x);
            for (Index j = 0; j < n; ++j) g[j] = fd.gradient[j];
        });
    }
    bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
        return guard.run([&] {
            const PointValue v = value(n, x);
            for (Index i = 0; i < m; ++i) g[i] = v.constraints.at(i);
        });
    }
    bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
        if (!values) {
            for (Index i = 0; i < m; ++i)
                for (Index j = 0; j < n; ++j) {
                    iRow[i * n + j] = i;
                    jCol[i * n + j] = j;
                }
            return true;
        }
        return guard.run([&] {
            const FiniteDifference& fd = gradient(n, x);
            for (Index i = 0; i < m; ++i)
                for (Index j = 0; j < n; ++j) values[i * n + j] = fd.jacobian[i][j];
        });
    }
    bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                               Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
        // Stop on the stop value, an evaluation error, or when the next gradient would not fit.
        return !(tracker_.stopValueReached() || guard.error || guard.budgetExhausted ||
                 tracker_.remaining() < static_cast<int>(p_.start.size()) + 1);
    }
    void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                           const Number*, const Number*, Number, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override {
        returned.assign(x, x + n);
    }

    CallbackGuard guard;
    std::vector<double> returned;

private:
    PointValue value(Index n, const Number* x) { return tracker_.evaluate(std::vector<double>(x, x + n)); }
    const FiniteDifference& gradient(Index n, const Number* x) {
        std::vector<double> xv(x, x + n);
        if (fdPoint_ != xv) {
            fd_ = calcFiniteDifference(tracker_, xv, p_.lower, p_.upper, s_.finiteDifferenceStep);
            fdPoint_ = xv;
        }
        return fd_;
    }

    const OptimizerProblem& p_;
    const OptimizerSettings& s_;
    TrackedEvaluator& tracker_;
    std::vector<double> fdPoint_;
    FiniteDifference fd_;
};

class IpoptOptimizer : public Optimizer {
public:
    std::string name() const override { return "ipopt"; }
    OptimizerOutcome minimize(const OptimizerProblem& p, const OptimizerSettings& s) const override {
        TrackedEvaluator tracker(p, 0, s.maxEvaluations, s.stopValue);
        Ipopt::SmartPtr<FiniteDifferenceNlp> nlp = new FiniteDifferenceNlp(p, s, tracker);
        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
        app->Options()->SetStringValue("sb", "yes");
        app->Options()->SetIntegerValue("print_level", 0);
        app->Options()->SetStringValue("hessian_approximation", "limited-memory");
        app->Options()->SetNumericValue("tol", kCalibrationSettings.ipoptTolerance);
        app->Options()->SetNumericValue("acceptable_tol", kCalibrationSettings.ipoptAcceptableTolerance);
        app->Options()->SetIntegerValue("max_iter", kCalibrationSettings.ipoptMaxIterations);
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        TranslatedStatus st;
        if (app->Initialize() != Ipopt::Solve_Succeeded) throw ComputationError("Ipopt: initialisation failed");
        st = translateIpoptStatus(static_cast<int>(app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)))));
        nlp->guard.rethrow();
        if (nlp->guard.budgetExhausted || (!tracker.stopValueReached() &&
                                           tracker.remaining() < static_cast<int>(p.start.size()) + 1 && !st.converged))
            st = {"maximum evaluations reached", false, false};
        else if (tracker.stopValueReached())
            st = {"stop value reached at a feasible point", true, false};
        else if (st.failure && !tracker.hasBest())
            throw ComputationError(st.status);
        std::vector<double> returned = nlp->returned.empty() ? tracker.best() : nlp->returned;
        return tracker.outcome(returned, st.status, st.converged);
    }
};

}  // namespace

std::unique_ptr<Optimizer> makeIpoptOptimizer() { return std::make_unique<IpoptOptimizer>(); }

}  // namespace forkbench

#include "bench/static_equilibrium.h"

#include "bench/coordinates.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

using namespace SimTK;

namespace {

constexpr int kMaxIterations = 300;
constexpr double kAcceptedRise = 2.0;
/// The first pseudo-time step after a rejected Newton step [s^2]: 1/dtau = 100 s^-2 is the
/// stiffness/mass of a 1.6 Hz mode, below the truck's rigid-body modes on its tyres.
constexpr double kFirstShortStep_s2 = 1e-1;

Vector residualAt(const ForkliftModel& model, State& s, const ElasticCoordinates& c) {
    model.system().realize(s, Stage::Acceleration);
    Vector r(static_cast<int>(c.uMatchingQ.size()));
    for (std::size_t i = 0; i < c.uMatchingQ.size(); ++i) r[int(i)] = s.getUDot()[UIndex(c.uMatchingQ[i])];
    return r;
}

double maxAbs(const Vector& v) {
    double m = 0;
    for (int i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
    return m;
}

}  // namespace

EquilibriumResult calcStaticEquilibrium(const ForkliftModel& model, double tolerance) {
    State s = model.defaultState();
    const ElasticCoordinates c = findElasticCoordinates(model, s);
    const int n = static_cast<int>(c.q.size());
    // Start with every tyre a little into the ground so each contact has stiffness
    // (the height of a free root: its 6th q with Euler angles).
    const MobilizedBody& root = model.matter().getMobilizedBody(model.rootBody());
    if (root.getNumQ(s) == 6 && !model.contacts().tyres().empty())
        s.updQ()[QIndex(root.getFirstQIndex(s) + 5)] = -0.02;
    s.updU() = 0;

    // Pseudo-transient continuation (switched evolution relaxation): each step solves
    // (I / dtau - J) dq = r, an implicit Euler step of the overdamped flow dq/dtau = udot(q),
    // which slides into a stable equilibrium. dtau grows while the residual falls, so the
    // smooth base model converges as in Newton (dtau starts huge); at a kink (a battery
    // meeting its bay wall, a joint taking up its play) a rejected step shrinks dtau and
    // the next one is a short, safe one instead of an overshoot into the stiff side.
    Vector r = residualAt(model, s, c);
    EquilibriumResult result;
    const double h = 1e-7;
    double dtau = 1e8;  // [s^2]: 1/dtau is far below any stiffness/mass of the truck
    Matrix J(n, n);
    bool jacobianCurrent = false;
    for (int it = 0; it < kMaxIterations; ++it) {
        result.iterations = it;
        if (maxAbs(r) < tolerance) break;
        if (!jacobianCurrent) {
            for (int j = 0; j < n; ++j) {
                State sp = s;
                sp.updQ()[QIndex(c.q[j])] += h;
                const Vector rp = residualAt(model, sp, c);
                for (int i = 0; i < n; ++i) J(i, j) = (rp[i] - r[i]) / h;
            }
            jacobianCurrent = true;
        }
        Matrix A = -J;
        for (int i = 0; i < n; ++i) A(i, i) += 1.0 / dtau;
        // Rank-revealing least squares: directions without stiffness (a battery inside its
        // play, a joint inside its dead band) are neutral and get the minimum-norm step.
        FactorQTZ qtz(A, 1e-10);
        Vector dq(n);
        qtz.solve(r, dq);
        // No step moves a coordinate by more than 10 mm / 0.01 rad.
        const double biggest = maxAbs(dq);
        if (biggest > 0.01) dq *= 0.01 / biggest;
        State trial = s;
        for (int j = 0; j < n; ++j) trial.updQ()[QIndex(c.q[j])] += dq[j];
        const Vector rt = residualAt(model, trial, c);
        const double before = r.norm(), after = rt.norm();
        // Pseudo-time steps need not lower |udot| (it is not the flow's Lyapunov function:
        // the potential energy is), so a moderate rise is accepted; a jump means the step
        // crossed a kink into a stiff region and is retried shorter.
        if (after < kAcceptedRise * before) {
            s = trial;
            r = rt;
            jacobianCurrent = false;
            dtau *= std::clamp(before / after, 2.0, 10.0);
        } else {
            dtau = std::min(dtau, kFirstShortStep_s2) * 0.25;
        }
    }
    result.maxResidual = maxAbs(r);
    if (!(result.maxResidual < tolerance)) {
        int worst = 0;
        for (int i = 0; i < n; ++i)
            if (std::abs(r[i]) > std::abs(r[worst])) worst = i;
        std::ostringstream msg;
        msg << "static equilibrium did not converge after " << result.iterations << " iterations: residual "
            << r[worst] << " on " << c.names[worst] << " (tolerance " << tolerance << ")";
        throw ComputationError(msg.str());
    }
    // The state carries the drive of the truck at rest on its loaded tyres: target speed 0
    // and the rolling radius, as the bump run sets them. Left at the default radius (1 m),
    // the speed loop's damping 2 pi f_bw (m / n) r^2 in a linearisation about this state
    // would be (1 / r)^2 times that of the run. The forces at rest do not depend on it.
    model.system().realize(s, Stage::Velocity);
    const double rollingRadius = model.calcRollingRadius(s);
    if (rollingRadius > 0) model.setDriveTarget(s, 0.0, rollingRadius);
    model.system().realize(s, Stage::Acceleration);
    result.state = s;
    return result;
}

}  // namespace forkbench

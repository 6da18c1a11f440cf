// Eigen only: this file must not see Simbody headers (see bench/CMakeLists.txt).
#include "bench/modal_analysis.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>

namespace forkbench {

namespace {

using cd = std::complex<double>;

struct Candidate {
    Mode mode;
    double score[3] = {0, 0, 0};  ///< bounce, pitch, roll pattern strength
    double mastShare = 0;         ///< the mast tilt's share of the kinetic energy
    double lateralShare = 0;      ///< the mast sway's
    double liftShare = 0;         ///< the lift slides' share
};

/// The slides' kinetic-energy share at unit modal mass: y_l^H M_l y_l over their block.
double calcLiftShare(const LinearisedModel& lin, const Eigen::VectorXcd& y) {
    const int n = lin.liftSlides;
    cd e = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            e += std::conj(y[lin.liftOutput + i]) * lin.liftMass[std::size_t(i) * n + j] * y[lin.liftOutput + j];
    return e.real();
}

/// Rigid plane z = h + theta_x y - theta_y x through the hub displacements (least squares).
Eigen::Vector3d fitHubPlane(const LinearisedModel& lin, const Eigen::VectorXcd& y) {
    const int nh = static_cast<int>(lin.hubOutputs.size());
    Eigen::MatrixXd A(nh, 3);
    Eigen::VectorXd b(nh);
    for (int i = 0; i < nh; ++i) {
        A(i, 0) = 1.0;
        A(i, 1) = lin.hubY[i];
        A(i, 2) = -lin.hubX[i];
        b(i) = y[i].real();
    }
    return A.colPivHouseholderQr().solve(b);
}

/// The shares of the kinetic energy in the rigid truck's heave, roll and pitch about its
/// centre of mass (see the header), for the mode's velocities `u` over the eigenvalue:
/// v = u / lambda with v^H M v = 1 at unit modal mass.
template <class MassMatrix>
Eigen::Vector3d calcRigidShares(const LinearisedModel& lin, const MassMatrix& M, const Eigen::VectorXcd& v) {
    const int r = lin.chassisVelocity;
    if (r < 0) return Eigen::Vector3d::Zero();
    const Eigen::VectorXcd momentum = (M * v).segment(r, 6);
    const Eigen::Matrix<double, 6, 6> Mrr = M.block(r, r, 6, 6);
    const Eigen::Matrix<cd, 6, 1> twist = Mrr.cast<cd>().ldlt().solve(momentum);
    const Eigen::Vector3cd w = twist.head(3);
    const Eigen::Vector3d offset(lin.truckCentreOffset[0], lin.truckCentreOffset[1], lin.truckCentreOffset[2]);
    // w x c by hand: Eigen's cross product of complex vectors returns the conjugate.
    const Eigen::Vector3cd wxc(w[1] * offset[2] - w[2] * offset[1], w[2] * offset[0] - w[0] * offset[2],
                               w[0] * offset[1] - w[1] * offset[0]);
    const Eigen::Vector3cd vCentre = twist.tail(3) + wxc;
    const double total = (v.adjoint() * M * v).real()(0, 0);
    if (!(total > 0)) return Eigen::Vector3d::Zero();
    // A truck on its tyres rolls and pitches about axes near the ground: its centre of mass
    // sways with the roll and surges with the pitch, and that motion is the roll's and the
    // pitch's (a sway or surge of its own moves no hub up or down, so its hub pattern is nil).
    const double m = lin.truckMass;
    return Eigen::Vector3d(m * std::norm(vCentre[2]), lin.truckRollInertia * std::norm(w[0]) + m * std::norm(vCentre[1]),
                           lin.truckPitchInertia * std::norm(w[1]) + m * std::norm(vCentre[0])) /
           total;
}

/// Score of each label for one mode normalised to unit modal mass (see the header).
/// `y` holds the outputs: hub z entries, then chassis z, roll, pitch; `rigid` the rigid
/// truck's heave, roll and pitch shares.
void scoreShape(const LinearisedModel& lin, const Eigen::VectorXcd& y, const Eigen::Vector3d& rigid, Candidate& c) {
    const int nh = static_cast<int>(lin.hubOutputs.size());
    if (nh < 3) return;
    double pattern[3] = {0, 0, 0}, hubNorm2 = 0;
    for (int i = 0; i < nh; ++i) {
        const double v = y[i].real();
        pattern[0] += v;
        pattern[1] += v * lin.hubFront[i];
        pattern[2] += v * lin.hubLeft[i];
        hubNorm2 += v * v;
    }
    const Eigen::Vector3d plane = fitHubPlane(lin, y);  // heave, roll, pitch of the hubs
    const double chassis[3] = {y[nh].real(), y[nh + 1].real(), y[nh + 2].real()};
    // The rigid truck's share of the kinetic energy in each motion, where the hubs' plane
    // moves the same way as the chassis (else zero).
    const int planeIndex[3] = {0, 2, 1}, chassisIndex[3] = {0, 2, 1}, rigidIndex[3] = {0, 2, 1};
    double energy[3];
    for (int k = 0; k < 3; ++k)
        energy[k] = plane(planeIndex[k]) * chassis[chassisIndex[k]] > 0 ? rigid(rigidIndex[k]) : 0.0;
    for (int k = 0; k < 3; ++k)
        c.score[k] = hubNorm2 > 0 ? pattern[k] * pattern[k] / (nh * hubNorm2) * energy[k] : 0.0;
}

}  // namespace

std::vector<Mode> calcModes(const LinearisedModel& lin, double maxFrequency_hz) {
    const int n = lin.size, np = lin.positions, nv = n - np;
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> A(lin.A.data(), n, n);
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> M(
        lin.massMatrix.data(), nv, nv);
    const int nOut = static_cast<int>(lin.outputNames.size());
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> C(
        lin.outputs.data(), nOut, np);

    const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, true);
    const Eigen::VectorXcd lambda = solver.eigenvalues();
    const Eigen::MatrixXcd vectors = solver.eigenvectors();

    std::vector<Candidate> candidates;
    for (int k = 0; k < n; ++k) {
        const cd l = lambda[k];
        if (l.imag() <= 1e-9 * std::abs(l)) continue;  // keep one of each oscillating pair
        const double fd = l.imag() / (2 * M_PI);
        if (fd >= maxFrequency_hz && lin.mastTiltOutput < 0 && lin.liftOutput < 0) continue;
        Eigen::VectorXcd x = vectors.col(k);
        // Unit modal mass from the velocity part: u = lambda q, T = u^H M u / |lambda|^2.
        const Eigen::VectorXcd u = x.tail(nv);
        const double modalMass = (u.adjoint() * M * u).real()(0, 0) / std::norm(l);
        if (modalMass > 0) x /= std::sqrt(modalMass);
        Eigen::VectorXcd y = C * x.head(np);
        // Rotate the phase so the largest hub entry is real and positive.
        int big = 0;
        for (int i = 0; i < static_cast<int>(lin.hubOutputs.size()); ++i)
            if (std::abs(y[i]) > std::abs(y[big])) big = i;
        const cd phase = std::abs(y[big]) > 0 ? std::conj(y[big]) / std::abs(y[big]) : cd(1);
        y *= phase;
        Candidate c;
        c.mode.frequency_hz = fd;
        c.mode.undamped_hz = std::abs(l) / (2 * M_PI);
        c.mode.damping_ratio = -l.real() / std::abs(l);
        c.mode.label = "other";
        // A label names a resonance: below 1/sqrt(2) of critical damping a mode's receptance
        // has a peak, above it the motion only decays (no test would find a line there).
        const bool resonates = c.mode.damping_ratio < 1 / std::sqrt(2.0);
        if (fd < maxFrequency_hz && resonates)
            scoreShape(lin, y, calcRigidShares(lin, M, Eigen::VectorXcd(x.tail(nv) / l)), c);
        if (resonates && lin.mastTiltOutput >= 0) c.mastShare = lin.mastTiltInertia * std::norm(y[lin.mastTiltOutput]);
        if (resonates && lin.mastLateralOutput >= 0)
            c.lateralShare = lin.mastLateralInertia * std::norm(y[lin.mastLateralOutput]);
        if (resonates && lin.liftOutput >= 0) c.liftShare = calcLiftShare(lin, y);
        const double scale = std::abs(y[big]) > 0 ? 1.0 / std::abs(y[big]) : 1.0;
        for (int i = 0; i < nOut; ++i) c.mode.shape[lin.outputNames[i]] = y[i].real() * scale;
        candidates.push_back(c);
    }

    // Exactly one mode per label: the assignment of three distinct modes to (bounce,
    // pitch, roll) with the largest total pattern strength (brute force; few modes).
    const int m = static_cast<int>(candidates.size());
    double best = -1;
    int choice[3] = {-1, -1, -1};
    for (int b = 0; b < m; ++b)
        for (int p = 0; p < m; ++p)
            for (int r = 0; r < m; ++r) {
                if (b == p || b == r || p == r) continue;
                const double total = candidates[b].score[0] + candidates[p].score[1] + candidates[r].score[2];
                if (total > best) {
                    best = total;
                    choice[0] = b;
                    choice[1] = p;
                    choice[2] = r;
                }
            }
    const char* labels[3] = {"bounce", "pitch", "roll"};
    for (int i = 0; i < 3; ++i)  // a label no mode shows at all (a chassis held fixed) stays unused
        if (choice[i] >= 0 && candidates[choice[i]].score[i] > 0) candidates[choice[i]].mode.label = labels[i];
    // The mast's tilt and sway: each the unlabelled mode it dominates most, at least half its energy.
    for (const auto& [share, label] : {std::pair{&Candidate::mastShare, "mast_tilt"},
                                       std::pair{&Candidate::lateralShare, "mast_lateral"}}) {
        Candidate* mast = nullptr;
        for (auto& c : candidates)
            if (c.mode.label == "other" && c.*share >= 0.5 && (!mast || c.*share > mast->*share)) mast = &c;
        if (mast) mast->mode.label = label;
    }
    // The lift's bounce on its columns: the lowest unlabelled mode the slides dominate (above
    // it the chains' own mode, stage against carriage, is theirs too).
    Candidate* lift = nullptr;
    for (auto& c : candidates)
        if (c.mode.label == "other" && c.liftShare >= 0.5 && (!lift || c.mode.frequency_hz < lift->mode.frequency_hz))
            lift = &c;
    if (lift) lift->mode.label = "mast_lift";

    std::vector<Mode> modes;
    for (const auto& c : candidates)
        if (c.mode.frequency_hz < maxFrequency_hz || c.mode.label != "other") modes.push_back(c.mode);
    std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
    return modes;
}

}  // namespace forkbench

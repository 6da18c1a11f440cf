#include "calibration/confidence_intervals.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace forkbench {

double calcMisfitRatio(const std::vector<double>& residuals, const std::vector<double>& sigma) {
    double rr = 0, ss = 0;
    for (std::size_t i = 0; i < residuals.size() && i < sigma.size(); ++i)
        if (sigma[i] > 0) rr += residuals[i] * residuals[i], ss += sigma[i] * sigma[i];
    return ss > 0 ? rr / ss : 0.0;
}

std::vector<ParameterInterval> calcConfidenceIntervals(const std::vector<double>& jacobian, std::size_t m,
                                                       const std::vector<double>& sigma, const std::vector<double>& z,
                                                       const std::vector<double>& lowerZ,
                                                       const std::vector<double>& upperZ,
                                                       const ConfidenceSettings& settings) {
    const std::size_t n = z.size();
    if (jacobian.size() != m * n || sigma.size() != m || lowerZ.size() != n || upperZ.size() != n)
        throw ComputationError("confidence intervals: the Jacobian, the noise and the parameters do not match");
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
        jacobian.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    // (J^T J)^+ from the SVD of J: V S^-2 V^T over the kept singular values.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::MatrixXd& V = svd.matrixV();
    const double sMax = s.size() ? s(0) : 0.0;
    Eigen::MatrixXd pinv = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    Eigen::VectorXd droppedShare = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (Eigen::Index k = 0; k < s.size(); ++k) {
        if (sMax > 0 && s(k) >= settings.relativeSingularValue * sMax)
            pinv += V.col(k) * V.col(k).transpose() / (s(k) * s(k));
        else
            droppedShare += V.col(k).cwiseAbs2();
    }
    const Eigen::Map<const Eigen::VectorXd> sig(sigma.data(), static_cast<Eigen::Index>(m));
    const Eigen::MatrixXd JtSJ = J.transpose() * sig.cwiseAbs2().asDiagonal() * J;
    const Eigen::MatrixXd cov = pinv * JtSJ * pinv;

    std::vector<ParameterInterval> out(n);
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
        ParameterInterval& p = out[j];
        const Eigen::Index jj = static_cast<Eigen::Index>(j);
        // A parameter mostly along a direction the data do not see is not fixed, whatever the
        // pseudo-inverse says about the part it kept.
        p.standardError_z = droppedShare(jj) > 0.5 ? inf : std::sqrt(std::max(0.0, cov(jj, jj)));
        const double half = settings.quantile * p.standardError_z;
        p.lower_z = std::max(lowerZ[j], z[j] - half);
        p.upper_z = std::min(upperZ[j], z[j] + half);
        p.identified = std::isfinite(half) && 2.0 * half < settings.identifiedFraction * (upperZ[j] - lowerZ[j]);
    }
    return out;
}

}  // namespace forkbench

#pragma once
/// Confidence intervals of a least-squares fit: which unknowns the data fix, and how well.
///
/// With J the Jacobian of the residuals at the solution (optimiser coordinates z) and the
/// residuals' noise standard deviations sigma_i (record_objective.h: from the run-to-run
/// scatter of the fitted runs), the estimator's covariance is the sandwich
///   Cov(z) = (J^T J)^+ J^T diag(sigma^2) J (J^T J)^+
/// (the fit's weights are not the inverse noise variances, so the plain (J^T W J)^-1 would
/// be wrong). The pseudo-inverse drops the directions whose singular value is below
/// relativeSingularValue of the largest: a parameter with a large share of such a direction
/// gets an infinite interval. A 95 % interval in z is z +- q sqrt(Cov_jj) (q = 1.96), mapped to
/// physical values through the parameter's coordinate (asymmetric for log scaling) and
/// clipped to its bounds. The data fix a parameter when its interval spans less than
/// `identifiedFraction` of its bound range in z.
#include <vector>

namespace forkbench {

struct ParameterInterval {
    double standardError_z = 0;     ///< sqrt(Cov_jj) in optimiser coordinates (inf: not fixed)
    double lower_z = 0, upper_z = 0;  ///< the 95 % interval in optimiser coordinates
    bool identified = false;
};

struct ConfidenceSettings {
    double quantile = 1.96;
    double relativeSingularValue = 0.01;
    double identifiedFraction = 0.5;
};

/// The misfit ratio sum r_i^2 / sum sigma_i^2 of the residuals at the solution against their
/// noise (the Birge ratio): about 1 when the scatter explains the residual, above 1 by the
/// model error. Residuals with sigma 0 are left out; 0 when none remains.
double calcMisfitRatio(const std::vector<double>& residuals, const std::vector<double>& sigma);

/// @param jacobian  row-major m x n
/// @param sigma  m noise standard deviations (residual units)
/// @param z, lowerZ, upperZ  the solution and the bounds (n each)
std::vector<ParameterInterval> calcConfidenceIntervals(const std::vector<double>& jacobian, std::size_t m,
                                                       const std::vector<double>& sigma, const std::vector<double>& z,
                                                       const std::vector<double>& lowerZ,
                                                       const std::vector<double>& upperZ,
                                                       const ConfidenceSettings& settings = {});

}  // namespace forkbench

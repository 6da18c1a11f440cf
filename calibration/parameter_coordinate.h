#pragma once
/// A parameter's optimiser coordinate: the well-conditioned z the optimisers work in, and the
/// map to and from the physical value (parameter_map.h binds them to a calibration's unknowns;
/// the diagnosis scales its own with the same code, diagnosis_candidate.h).
#include "calibration/calibration_spec.h"

#include <vector>

namespace forkbench {

/// How a linear-scaled coordinate is normalised.
enum class LinearScaling {
    RelativeToOrigin,  ///< w = |x0|: z is a relative change (the calibration)
    QuarterRange,      ///< w = (upper - lower) / 4: the range spans four units (the diagnosis)
};

/// One parameter's optimiser coordinate z around an origin x0 (z = 0), `unit` being the
/// change of x (of ln x) per optimiser unit relative to the plain scaling:
///   log scale:    z = ln(x / x0) / unit        x = x0 exp(z unit)
///   linear scale: z = (x - x0) / w / unit      x = x0 + z unit w,   w by LinearScaling
/// toPhysical clamps to [lower, upper]: round-off at a bound must not leave the box.
struct ParameterCoordinate {
    ParameterScale scale = ParameterScale::Log;
    double origin = 1, lower = 0, upper = 0;
    double width = 1;  ///< w
    double unit = 1;

    ParameterCoordinate(ParameterScale scale, double origin, double lower, double upper, LinearScaling linear,
                        double unit = 1.0);
    double toOptimiser(double x) const;
    double toPhysical(double z) const;
};

/// The same element by element.
std::vector<double> toOptimiser(const std::vector<ParameterCoordinate>& c, const std::vector<double>& physical);
std::vector<double> toPhysical(const std::vector<ParameterCoordinate>& c, const std::vector<double>& z);
/// The bounds in optimiser coordinates.
std::vector<double> lowerZ(const std::vector<ParameterCoordinate>& c);
std::vector<double> upperZ(const std::vector<ParameterCoordinate>& c);

}  // namespace forkbench

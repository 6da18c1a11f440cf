#include "calibration/parameter_coordinate.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

ParameterCoordinate::ParameterCoordinate(ParameterScale scale_, double origin_, double lower_, double upper_,
                                         LinearScaling linear, double unit_)
    : scale(scale_), origin(origin_), lower(lower_), upper(upper_),
      width(linear == LinearScaling::RelativeToOrigin ? std::fabs(origin_) : (upper_ - lower_) / 4.0), unit(unit_) {}

double ParameterCoordinate::toOptimiser(double x) const {
    return (scale == ParameterScale::Log ? std::log(x / origin) : (x - origin) / width) / unit;
}

double ParameterCoordinate::toPhysical(double z) const {
    const double x = scale == ParameterScale::Log ? origin * std::exp(z * unit) : origin + z * unit * width;
    return std::min(std::max(x, lower), upper);
}

std::vector<double> toOptimiser(const std::vector<ParameterCoordinate>& c, const std::vector<double>& physical) {
    std::vector<double> z(c.size());
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = c[i].toOptimiser(physical[i]);
    return z;
}

std::vector<double> toPhysical(const std::vector<ParameterCoordinate>& c, const std::vector<double>& z) {
    std::vector<double> x(c.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = c[i].toPhysical(z[i]);
    return x;
}

std::vector<double> lowerZ(const std::vector<ParameterCoordinate>& c) {
    std::vector<double> z(c.size());
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = c[i].toOptimiser(c[i].lower);
    return z;
}

std::vector<double> upperZ(const std::vector<ParameterCoordinate>& c) {
    std::vector<double> z(c.size());
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = c[i].toOptimiser(c[i].upper);
    return z;
}

}  // namespace forkbench

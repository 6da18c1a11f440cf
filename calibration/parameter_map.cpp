#include "calibration/parameter_map.h"

#include "common/errors.h"
#include "common/json_input.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace forkbench {

namespace {

/// The table rows of a parameter name (parseParameterName has checked that they exist).
void resolveTerm(BoundParameter& b) {
    if (b.parts.kind == "contact") {
        b.surface = findTerm(kContactSurfaces, b.parts.surface);
        b.contact = findTerm(kContactTerms, b.parts.term);
        b.unit = b.contact->unit;
    } else {
        b.hub = findTerm(kHubTerms, b.parts.term);
        b.unit = b.hub->unit;
    }
}

/// The value of a contact term in an axle's contacts, of a hub term in a bushing law
/// (const or not, as the argument).
template <class Axle>
auto& contactValue(Axle& axle, const BoundParameter& b) {
    return (axle.*(b.surface->law)).*(b.contact->value);
}
template <class Law>
auto& hubValue(Law& law, const BoundParameter& b) {
    return (law.*(b.hub->vector))[b.hub->axis];
}

std::vector<std::string> hubBushingsOf(const VehicleSpec& v, const std::string& axle) {
    std::vector<std::string> names;
    for (const auto& s : v.stations)
        if (s.axle == axle) names.push_back(s.bushing);
    return names;
}

/// The value of a parameter in a vehicle (hub terms must agree across the axle).
double readValue(const VehicleSpec& v, const BoundParameter& b, const std::string& where) {
    const ParameterName& n = b.parts;
    if (b.contact) {
        auto it = v.contacts.find(n.axle);
        if (it == v.contacts.end())
            throw InputError(where + ": the vehicle " + v.file + " has no tyre_contacts axle \"" + n.axle + "\"");
        return contactValue(it->second, b);
    }
    const std::vector<std::string> bushings = hubBushingsOf(v, n.axle);
    if (bushings.empty())
        throw InputError(where + ": the vehicle " + v.file + " has no wheel station on axle \"" + n.axle + "\"");
    double value = 0;
    for (std::size_t i = 0; i < bushings.size(); ++i) {
        const double x = hubValue(v.bushing(bushings[i]).law, b);
        if (i == 0) {
            value = x;
        } else if (x != value) {
            std::ostringstream msg;
            msg << where << ": hub bushings \"" << bushings[0] << "\" and \"" << bushings[i] << "\" of axle \""
                << n.axle << "\" differ in " << n.term << " (" << value << " vs " << x
                << "): the homologous rule needs one value per axle";
            throw InputError(msg.str());
        }
    }
    return value;
}

}  // namespace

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

ParameterMap::ParameterMap(const CalibrationSpec& spec, const VehicleSpec& vehicle) {
    for (const ParameterSpec& p : spec.parameters) {
        const std::string where = spec.file + ": " + p.field;
        BoundParameter b;
        b.name = p.name;
        b.parts = parseParameterName(p.name, where + ".name");
        b.scale = p.scale;
        resolveTerm(b);
        b.initial = readValue(vehicle, b, where + ".name");
        b.lower = p.lower ? *p.lower : b.initial * *p.lowerFactor;
        b.upper = p.upper ? *p.upper : b.initial * *p.upperFactor;
        std::ostringstream msg;
        if (b.scale == ParameterScale::Log && !(b.initial > 0)) {
            msg << where << ": parameter \"" << b.name << "\" has the value " << b.initial << " in " << vehicle.file
                << ": log scaling needs a positive value (use \"scale\": \"linear\")";
            throw InputError(msg.str());
        }
        if (b.scale == ParameterScale::Linear && b.initial == 0) {
            msg << where << ": parameter \"" << b.name << "\" is 0 in " << vehicle.file
                << ": linear scaling is relative to the initial value, which must not be 0";
            throw InputError(msg.str());
        }
        if (b.lower > b.upper) {
            msg << where << ": bounds of \"" << b.name << "\": lower " << b.lower << " is greater than upper "
                << b.upper;
            throw InputError(msg.str());
        }
        if (b.scale == ParameterScale::Log && !(b.lower > 0)) {
            msg << where << ".lower: " << b.lower << " must be positive for log scaling of \"" << b.name << "\"";
            throw InputError(msg.str());
        }
        if (b.initial < b.lower || b.initial > b.upper) {
            msg << where << ": the initial value " << b.initial << " of \"" << b.name << "\" (from " << vehicle.file
                << ") is outside the bounds [" << b.lower << ", " << b.upper << "]";
            throw InputError(msg.str());
        }
        parameters_.push_back(b);
    }
    coordinates_ = coordinates(initialPhysical(), LinearScaling::RelativeToOrigin, 1.0);
}

std::vector<std::string> ParameterMap::names() const {
    std::vector<std::string> n;
    for (const auto& p : parameters_) n.push_back(p.name);
    return n;
}

std::vector<double> ParameterMap::initialPhysical() const {
    std::vector<double> x;
    for (const auto& p : parameters_) x.push_back(p.initial);
    return x;
}

std::vector<ParameterCoordinate> ParameterMap::coordinates(const std::vector<double>& origin, LinearScaling linear,
                                                           double unit) const {
    std::vector<ParameterCoordinate> c;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        c.emplace_back(p.scale, origin.at(i), p.lower, p.upper, linear, unit);
    }
    return c;
}

std::vector<double> ParameterMap::toOptimiser(const std::vector<double>& physical) const {
    return forkbench::toOptimiser(coordinates_, physical);
}
std::vector<double> ParameterMap::toPhysical(const std::vector<double>& z) const {
    return forkbench::toPhysical(coordinates_, z);
}
std::vector<double> ParameterMap::lowerZ() const { return forkbench::lowerZ(coordinates_); }
std::vector<double> ParameterMap::upperZ() const { return forkbench::upperZ(coordinates_); }

VehicleSpec ParameterMap::apply(const VehicleSpec& base, const std::vector<double>& physical) const {
    if (physical.size() != parameters_.size())
        throw InputError("ParameterMap::apply: " + std::to_string(physical.size()) + " values for " +
                         std::to_string(parameters_.size()) + " parameters");
    VehicleSpec v = base;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        if (p.contact) {
            contactValue(v.contacts.at(p.parts.axle), p) = physical[i];
        } else {
            for (const std::string& b : hubBushingsOf(v, p.parts.axle)) hubValue(v.updBushing(b).law, p) = physical[i];
        }
    }
    validateVehicleSpec(v);
    return v;
}

void ParameterMap::applyToJson(nlohmann::json& vehicle, const std::vector<double>& physical) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        const ParameterName& n = p.parts;
        if (p.contact) {
            vehicle.at("tyre_contacts").at(n.axle).at(p.surface->name)[p.contact->jsonKey] = physical[i];
            continue;
        }
        std::vector<std::string> bushings;
        for (const auto& s : vehicle.at("wheel_stations"))
            if (s.at("axle").get<std::string>() == n.axle) bushings.push_back(s.at("bushing").get<std::string>());
        for (auto& b : vehicle.at("bushings")) {
            if (std::find(bushings.begin(), bushings.end(), b.at("name").get<std::string>()) == bushings.end()) continue;
            const std::string key = p.hub->jsonKey;
            if (!b.contains(key)) b[key] = {0.0, 0.0, 0.0};
            b[key][p.hub->axis] = physical[i];
        }
    }
}

}  // namespace forkbench

#include "calibration/parameter_map.h"

#include "common/errors.h"
#include "common/json_input.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace forkbench {

namespace {

int axisIndex(char c) { return c == 'x' ? 0 : c == 'y' ? 1 : 2; }

/// The vector of a bushing law a hub term lives in, and its JSON key.
Vec3d& hubVector(BushingLawSpec& law, const std::string& term) {
    const bool stiffness = term[0] == 'K';
    const bool translation = term[1] == 't';
    if (translation) return stiffness ? law.stiffness_translation_N_per_m : law.damping_translation_N_s_per_m;
    return stiffness ? law.stiffness_rotation_N_m_per_rad : law.damping_rotation_N_m_s_per_rad;
}

std::string hubJsonKey(const std::string& term) {
    const bool stiffness = term[0] == 'K';
    if (term[1] == 't') return stiffness ? "stiffness_translation_N_per_m" : "damping_translation_N_s_per_m";
    return stiffness ? "stiffness_rotation_N_m_per_rad" : "damping_rotation_N_m_s_per_rad";
}

std::string hubUnit(const std::string& term) {
    if (term[1] == 't') return term[0] == 'K' ? "N/m" : "N s/m";
    return term[0] == 'K' ? "N m/rad" : "N m s/rad";
}

double& contactValue(ContactLawSpec& law, const std::string& term) {
    if (term == "K") return law.stiffness_N_per_m_pow;
    if (term == "Cmax") return law.damping_max_N_s_per_m;
    if (term == "m") return law.exponent;
    return law.full_damping_depth_m;
}

std::string contactJsonKey(const std::string& term) {
    if (term == "K") return "stiffness_N_per_m_pow";
    if (term == "Cmax") return "damping_max_N_s_per_m";
    if (term == "m") return "exponent";
    return "full_damping_depth_m";
}

std::string contactUnit(const std::string& term) {
    if (term == "K") return "N/m^m";
    if (term == "Cmax") return "N s/m";
    if (term == "m") return "1";
    return "m";
}

std::vector<std::string> hubBushingsOf(const VehicleSpec& v, const std::string& axle) {
    std::vector<std::string> names;
    for (const auto& s : v.stations)
        if (s.axle == axle) names.push_back(s.bushing);
    return names;
}

/// The value of a parameter in a vehicle (hub terms must agree across the axle).
double readValue(const VehicleSpec& v, const ParameterName& n, const std::string& where) {
    if (n.kind == "contact") {
        auto it = v.contacts.find(n.axle);
        if (it == v.contacts.end())
            throw InputError(where + ": the vehicle " + v.file + " has no tyre_contacts axle \"" + n.axle + "\"");
        AxleContactSpec a = it->second;
        return contactValue(n.surface == "ground" ? a.ground : a.obstacle, n.term);
    }
    const std::vector<std::string> bushings = hubBushingsOf(v, n.axle);
    if (bushings.empty())
        throw InputError(where + ": the vehicle " + v.file + " has no wheel station on axle \"" + n.axle + "\"");
    double value = 0;
    for (std::size_t i = 0; i < bushings.size(); ++i) {
        BushingLawSpec law = v.bushing(bushings[i]).law;
        const double x = hubVector(law, n.term)[axisIndex(n.term[2])];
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

ParameterMap::ParameterMap(const CalibrationSpec& spec, const VehicleSpec& vehicle) {
    for (const ParameterSpec& p : spec.parameters) {
        const std::string where = spec.file + ": " + p.field;
        BoundParameter b;
        b.name = p.name;
        b.parts = parseParameterName(p.name, where + ".name");
        b.scale = p.scale;
        b.initial = readValue(vehicle, b.parts, where + ".name");
        b.unit = b.parts.kind == "contact" ? contactUnit(b.parts.term) : hubUnit(b.parts.term);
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

std::vector<double> ParameterMap::toOptimiser(const std::vector<double>& physical) const {
    std::vector<double> z(parameters_.size());
    for (std::size_t i = 0; i < z.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        z[i] = p.scale == ParameterScale::Log ? std::log(physical[i] / p.initial)
                                              : (physical[i] - p.initial) / std::fabs(p.initial);
    }
    return z;
}

std::vector<double> ParameterMap::toPhysical(const std::vector<double>& z) const {
    std::vector<double> x(parameters_.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        x[i] = p.scale == ParameterScale::Log ? p.initial * std::exp(z[i]) : p.initial + std::fabs(p.initial) * z[i];
        // Round-off at a bound must not leave the box.
        x[i] = std::min(std::max(x[i], p.lower), p.upper);
    }
    return x;
}

std::vector<double> ParameterMap::lowerZ() const {
    std::vector<double> l(parameters_.size());
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        l[i] = p.scale == ParameterScale::Log ? std::log(p.lower / p.initial) : (p.lower - p.initial) / std::fabs(p.initial);
    }
    return l;
}

std::vector<double> ParameterMap::upperZ() const {
    std::vector<double> u(parameters_.size());
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        u[i] = p.scale == ParameterScale::Log ? std::log(p.upper / p.initial) : (p.upper - p.initial) / std::fabs(p.initial);
    }
    return u;
}

VehicleSpec ParameterMap::apply(const VehicleSpec& base, const std::vector<double>& physical) const {
    if (physical.size() != parameters_.size())
        throw InputError("ParameterMap::apply: " + std::to_string(physical.size()) + " values for " +
                         std::to_string(parameters_.size()) + " parameters");
    VehicleSpec v = base;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const ParameterName& n = parameters_[i].parts;
        if (n.kind == "contact") {
            AxleContactSpec& a = v.contacts.at(n.axle);
            contactValue(n.surface == "ground" ? a.ground : a.obstacle, n.term) = physical[i];
        } else {
            for (const std::string& b : hubBushingsOf(v, n.axle))
                hubVector(v.updBushing(b).law, n.term)[axisIndex(n.term[2])] = physical[i];
        }
    }
    validateVehicleSpec(v);
    return v;
}

void ParameterMap::applyToJson(nlohmann::json& vehicle, const std::vector<double>& physical) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const ParameterName& n = parameters_[i].parts;
        if (n.kind == "contact") {
            vehicle.at("tyre_contacts").at(n.axle).at(n.surface)[contactJsonKey(n.term)] = physical[i];
            continue;
        }
        std::vector<std::string> bushings;
        for (const auto& s : vehicle.at("wheel_stations"))
            if (s.at("axle").get<std::string>() == n.axle) bushings.push_back(s.at("bushing").get<std::string>());
        for (auto& b : vehicle.at("bushings")) {
            if (std::find(bushings.begin(), bushings.end(), b.at("name").get<std::string>()) == bushings.end()) continue;
            const std::string key = hubJsonKey(n.term);
            if (!b.contains(key)) b[key] = {0.0, 0.0, 0.0};
            b[key][axisIndex(n.term[2])] = physical[i];
        }
    }
}

}  // namespace forkbench

#include "calibration/parameter_map.h"

#include "bench/mass_balance.h"
#include "common/errors.h"
#include "common/json_input.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

namespace forkbench {

namespace {

std::string lawName(ContactTermLaw law) {
    switch (law) {
    case ContactTermLaw::Impact: return "impact";
    case ContactTermLaw::Tmeasy: return "tmeasy";
    case ContactTermLaw::Lugre: return "lugre";
    case ContactTermLaw::TmeasyLongitudinal: return "tmeasy";
    }
    return "";
}

/// A friction law's terms: the friction law the contact must use for them, and what they are
/// called in messages; none for the normal laws' terms.
struct FrictionTermLaw {
    FrictionLaw law;
    const char* terms;
};
std::optional<FrictionTermLaw> findFrictionTermLaw(ContactTermLaw law) {
    switch (law) {
    case ContactTermLaw::Lugre: return FrictionTermLaw{FrictionLaw::Lugre, "LuGre"};
    case ContactTermLaw::TmeasyLongitudinal: return FrictionTermLaw{FrictionLaw::Tmeasy, "TMeasy tread"};
    case ContactTermLaw::Impact:
    case ContactTermLaw::Tmeasy: return std::nullopt;
    }
    return std::nullopt;
}

/// The table rows of a parameter name (parseParameterName has checked that they exist); a
/// contact alias or term is resolved against the law the vehicle's contact uses.
void resolveTerm(BoundParameter& b, const VehicleSpec& v, const std::string& where) {
    const ParameterName& n = b.parts;
    if (n.kind == "hub") {
        b.hub = findTerm(kHubTerms, n.term);
        b.unit = b.hub->unit;
        return;
    }
    if (n.kind == "mass") {
        b.mass = findTerm(kMassTerms, n.term);
        b.unit = b.mass->unit;
        return;
    }
    b.surface = findTerm(kContactSurfaces, n.surface);
    const auto it = v.contacts.find(n.axle);
    if (it == v.contacts.end())
        throw InputError(where + ": the vehicle " + v.file + " has no tyre_contacts axle \"" + n.axle + "\"");
    const ContactLawSpec& law = it->second.*(b.surface->law);
    const ContactTermLaw normal = law.normal_law == NormalLaw::Tmeasy ? ContactTermLaw::Tmeasy : ContactTermLaw::Impact;
    if (const ContactAlias* alias = findTerm(kContactAliases, n.term))
        b.contact = findTerm(kContactTerms, normal == ContactTermLaw::Tmeasy ? alias->tmeasyTerm : alias->impactTerm);
    else
        b.contact = findTerm(kContactTerms, n.term);
    b.unit = b.contact->unit;
    if (const std::optional<FrictionTermLaw> friction = findFrictionTermLaw(b.contact->law)) {
        if (law.friction_law != friction->law)
            throw InputError(where + ": " + b.name + ": this contact uses the " + toString(law.friction_law) +
                             " friction law, not " + toString(friction->law) + " (in " + v.file + "); its " +
                             friction->terms + " terms " + contactTermNames(b.contact->law) + " need \"friction_law\": \"" +
                             toString(friction->law) + "\"");
    } else if (b.contact->law != normal)
        throw InputError(where + ": " + b.name + ": this contact uses the " + lawName(normal) +
                         " normal law (terms " + contactTermNames(normal) + ", or stiffness|damping) in " + v.file);
}

/// The value of a contact term in an axle's contacts, of a hub term in a bushing law.
double& contactValue(AxleContactSpec& axle, const BoundParameter& b) { return b.contact->value(axle.*(b.surface->law)); }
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

/// The part a mass term names (const or not, as the vehicle), or an InputError quoting `where`.
template <class Vehicle>
auto& massPart(Vehicle& v, const ParameterName& n, const std::string& where) {
    decltype(&v.bodies.front()) body = nullptr;
    for (auto& b : v.bodies)
        if (b.name == n.body) body = &b;
    if (!body) throw InputError(where + ": the vehicle " + v.file + " has no body \"" + n.body + "\"");
    decltype(&body->parts.front()) found = nullptr;
    int matches = 0;
    for (auto& p : body->parts)
        if (p.name == n.part) {
            found = &p;
            ++matches;
        }
    if (matches != 1)
        throw InputError(where + ": body \"" + n.body + "\" of the vehicle " + v.file + " has " +
                         (matches == 0 ? std::string("no part") : std::to_string(matches) + " parts") + " named \"" +
                         n.part + "\"");
    return *found;
}

/// The value of a parameter in a vehicle (hub terms must agree across the axle).
double readValue(const VehicleSpec& v, const BoundParameter& b, const std::string& where) {
    const ParameterName& n = b.parts;
    if (b.contact) {
        AxleContactSpec axle = v.contacts.at(n.axle);
        return contactValue(axle, b);
    }
    if (b.mass) {
        if (b.mass->partTerm) return massPart(v, n, where).center_m[b.mass->axis];
        for (const auto& body : v.bodies)
            if (body.name == n.body) return b.mass->axis == 0 ? body.Ixx_scale : body.Iyy_scale;
        throw InputError(where + ": the vehicle " + v.file + " has no body \"" + n.body + "\"");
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

/// The object of a body or of one of its parts in a vehicle file's JSON: a body-level mesh
/// is its own part, named as the body.
nlohmann::json& partJson(nlohmann::json& vehicle, const std::string& body, const std::string& part) {
    for (auto& b : vehicle.at("bodies")) {
        if (b.value("name", std::string()) != body) continue;
        if (part.empty() || (b.contains("mesh") && part == body && !b.contains("parts"))) return b;
        for (auto& p : b.at("parts"))
            if (p.value("name", std::string()) == part) return p;
    }
    throw InputError("vehicle file: no body/part \"" + body + "/" + part + "\" to write");
}

/// How many mass parameters a map may check at every corner of their box (2^n applies).
constexpr std::size_t kMaxCornerCheckedMassParameters = 6;

}  // namespace

ParameterMap::ParameterMap(const CalibrationSpec& spec, const VehicleSpec& vehicle) : vehicle_(vehicle) {
    std::vector<std::string> massFields;
    for (const ParameterSpec& p : spec.parameters) {
        const std::string where = spec.file + ": " + p.field;
        BoundParameter b;
        b.name = p.name;
        b.parts = parseParameterName(p.name, where + ".name");
        b.scale = p.scale;
        resolveTerm(b, vehicle, where + ".name");
        b.initial = readValue(vehicle, b, where + ".name");
        b.lower = p.lower ? *p.lower : p.lowerOffset ? b.initial + *p.lowerOffset : b.initial * *p.lowerFactor;
        b.upper = p.upper ? *p.upper : p.upperOffset ? b.initial + *p.upperOffset : b.initial * *p.upperFactor;
        const bool position = b.parts.isPosition();
        std::ostringstream msg;
        if (b.scale == ParameterScale::Log && !(b.initial > 0)) {
            msg << where << ": parameter \"" << b.name << "\" has the value " << b.initial << " in " << vehicle.file
                << ": log scaling needs a positive value (use \"scale\": \"linear\")";
            throw InputError(msg.str());
        }
        if (b.scale == ParameterScale::Linear && b.initial == 0 && !position) {
            msg << where << ": parameter \"" << b.name << "\" is 0 in " << vehicle.file
                << ": linear scaling is relative to the initial value, which must not be 0";
            throw InputError(msg.str());
        }
        if (b.lower > b.upper) {
            msg << where << ": bounds of \"" << b.name << "\": lower " << b.lower << " is greater than upper "
                << b.upper;
            throw InputError(msg.str());
        }
        if (position && !(b.lower < b.upper)) {
            msg << where << ": bounds of \"" << b.name << "\": lower and upper are both " << b.lower
                << " m: a position without a range is no unknown";
            throw InputError(msg.str());
        }
        if (b.scale == ParameterScale::Log && !(b.lower > 0)) {
            msg << where << ".lower: " << b.lower << " must be positive for log scaling of \"" << b.name << "\"";
            throw InputError(msg.str());
        }
        // A value a calibration left on its bound comes back from the file a rounding away
        // from it (a part's centre is written as its shifted position): it is on the bound.
        const double roundOff = 1e-12 * std::max({1.0, std::abs(b.lower), std::abs(b.upper)});
        if (b.initial < b.lower && b.initial >= b.lower - roundOff) b.initial = b.lower;
        if (b.initial > b.upper && b.initial <= b.upper + roundOff) b.initial = b.upper;
        if (b.initial < b.lower || b.initial > b.upper) {
            msg << where << ": the initial value " << b.initial << " of \"" << b.name << "\" (from " << vehicle.file
                << ") is outside the bounds [" << b.lower << ", " << b.upper << "]";
            throw InputError(msg.str());
        }
        if (b.mass) massFields.push_back(where);
        parameters_.push_back(b);
    }
    coordinates_ = coordinates(initialPhysical(), LinearScaling::RelativeToOrigin, 1.0);
    // The optimiser may go anywhere in the box: the mass balance must hold at its corners
    // (a solved mass stays positive, an inertia scale above its limit). The solved masses
    // are affine in the positions of the other parts, so the corners bound them there.
    std::vector<std::size_t> mass;
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        if (parameters_[i].mass) mass.push_back(i);
    if (mass.empty()) return;
    std::vector<std::vector<double>> corners;
    const std::vector<double> initial = initialPhysical();
    if (mass.size() <= kMaxCornerCheckedMassParameters) {
        for (std::size_t bits = 0; bits < (std::size_t(1) << mass.size()); ++bits) {
            std::vector<double> x = initial;
            for (std::size_t k = 0; k < mass.size(); ++k)
                x[mass[k]] = (bits >> k) & 1 ? parameters_[mass[k]].upper : parameters_[mass[k]].lower;
            corners.push_back(x);
        }
    } else {  // too many corners: each bound alone
        for (std::size_t k : mass)
            for (double bound : {parameters_[k].lower, parameters_[k].upper}) {
                std::vector<double> x = initial;
                x[k] = bound;
                corners.push_back(x);
            }
    }
    for (const auto& x : corners) {
        try {
            apply(vehicle, x);
        } catch (const InputError& e) {
            std::string fields;
            for (const auto& f : massFields) fields += (fields.empty() ? "" : ", ") + f;
            throw InputError(fields + ": the bounds of the mass parameters reach a vehicle the mass balance cannot hold: " +
                             e.what());
        }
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

std::vector<ParameterCoordinate> ParameterMap::coordinates(const std::vector<double>& origin, LinearScaling linear,
                                                           double unit) const {
    std::vector<ParameterCoordinate> c;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        c.emplace_back(p.scale, origin.at(i), p.lower, p.upper, p.parts.isPosition() ? LinearScaling::QuarterRange : linear,
                       unit);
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

namespace {

/// `base` with the values of `parameters` written in, the mass balance solved again if a mass
/// term is among them, and re-validated (ParameterMap::apply, applyParameterValues).
VehicleSpec writeValues(const std::vector<BoundParameter>& parameters, const VehicleSpec& base,
                        const std::vector<double>& physical) {
    VehicleSpec v = base;
    std::ostringstream massValues;  // for messages: "mass.chassis.counterweight.x = -2.7, ..."
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const BoundParameter& p = parameters[i];
        if (p.contact) {
            contactValue(v.contacts.at(p.parts.axle), p) = physical[i];
        } else if (p.mass) {
            massValues << (massValues.tellp() > 0 ? ", " : "") << p.name << " = " << physical[i];
            if (p.mass->partTerm)
                massPart(v, p.parts, p.name).center_m[p.mass->axis] = physical[i];
            else
                (p.mass->axis == 0 ? v.updBody(p.parts.body).Ixx_scale : v.updBody(p.parts.body).Iyy_scale) =
                    physical[i];
        } else {
            for (const std::string& b : hubBushingsOf(v, p.parts.axle)) hubValue(v.updBushing(b).law, p) = physical[i];
        }
    }
    if (massValues.tellp() > 0) {
        try {
            updateMassProperties(v);
        } catch (const InputError& e) {
            throw InputError(massValues.str() + ": " + e.what());
        }
    }
    validateVehicleSpec(v);
    return v;
}

}  // namespace

VehicleSpec ParameterMap::apply(const VehicleSpec& base, const std::vector<double>& physical) const {
    if (physical.size() != parameters_.size())
        throw InputError("ParameterMap::apply: " + std::to_string(physical.size()) + " values for " +
                         std::to_string(parameters_.size()) + " parameters");
    return writeValues(parameters_, base, physical);
}

VehicleSpec applyParameterValues(const VehicleSpec& base, const std::vector<NamedValue>& values,
                                 const std::string& where) {
    std::vector<BoundParameter> parameters;
    std::vector<double> physical;
    for (const NamedValue& value : values) {
        const std::string field = where + "." + value.name;
        BoundParameter b;
        b.name = value.name;
        b.parts = parseParameterName(value.name, field);
        resolveTerm(b, base, field);
        readValue(base, b, field);  // the vehicle has the term (and one value per axle)
        if (!std::isfinite(value.value)) throw InputError(field + ": " + formatNumber(value.value) + " is not a finite number");
        if (!b.parts.isPosition() && !b.mass && value.value < 0)
            throw InputError(field + ": " + formatNumber(value.value) + " must not be negative (" + b.unit + ")");
        if (b.mass && !b.mass->partTerm && !(value.value > 0))
            throw InputError(field + ": " + formatNumber(value.value) + " must be a positive inertia factor");
        parameters.push_back(b);
        physical.push_back(value.value);
    }
    try {
        return writeValues(parameters, base, physical);
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
}

void ParameterMap::applyToJson(nlohmann::json& vehicle, const std::vector<double>& physical) const {
    const VehicleSpec applied = apply(vehicle_, physical);
    bool massTerms = false;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const BoundParameter& p = parameters_[i];
        const ParameterName& n = p.parts;
        if (p.contact) {
            nlohmann::json& contact = vehicle.at("tyre_contacts").at(n.axle).at(p.surface->name);
            nlohmann::json& target = *p.contact->jsonObject ? contact.at(p.contact->jsonObject) : contact;
            target[p.contact->jsonKey] = physical[i];
            if (p.contact->law == ContactTermLaw::Tmeasy && std::string(p.contact->name) != "d") {
                // a1 or a2 calibrated: the parabola itself replaces the table or stiffnesses it came from.
                const TmeasyVerticalSpec& t = (applied.contacts.at(n.axle).*(p.surface->law)).tmeasy;
                for (const char* key : {"load_deflection_table", "stiffness_at_payload_N_per_m",
                                        "stiffness_at_twice_payload_N_per_m"})
                    target.erase(key);
                target["a1_N_per_m"] = t.a1_N_per_m;
                target["a2_N_per_m2"] = t.a2_N_per_m2;
            }
            continue;
        }
        if (p.mass) {
            massTerms = true;
            nlohmann::json& o = partJson(vehicle, n.body, n.part);
            if (!p.mass->partTerm) {
                o[p.mass->jsonKey] = physical[i];
            } else if (o.contains("mesh")) {  // the mesh moves with its position
                const double before = readValue(vehicle_, p, p.name);
                if (!o.contains("mesh_position_m")) o["mesh_position_m"] = {0.0, 0.0, 0.0};
                o["mesh_position_m"][p.mass->axis] = o["mesh_position_m"][p.mass->axis].get<double>() + physical[i] - before;
            } else {
                o["center_m"][p.mass->axis] = physical[i];
            }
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
    if (massTerms && applied.mass_balance) {  // the solved masses, so the file holds what was simulated
        for (const PartRef& ref : applied.mass_balance->solved_parts) {
            nlohmann::json& o = partJson(vehicle, ref.body, ref.part);
            ParameterName n;
            n.body = ref.body;
            n.part = ref.part;
            o.erase("density_kg_per_m3");
            o["mass_kg"] = massPart(applied, n, "mass_balance").mass_kg;
        }
    }
}

}  // namespace forkbench

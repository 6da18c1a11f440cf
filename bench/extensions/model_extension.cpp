#include "bench/extensions/model_extension.h"

#include "bench/extensions/catalogue.h"
#include "common/errors.h"

#include "common/number_format.h"

#include <cmath>
#include <set>
#include <sstream>

namespace forkbench {

const std::vector<std::unique_ptr<ModelExtension>>& extensionCatalogue() {
    static const std::vector<std::unique_ptr<ModelExtension>> catalogue = [] {
        std::vector<std::unique_ptr<ModelExtension>> c;
        c.push_back(extensions::makeBatteryRattle());
        c.push_back(extensions::makeRearBacklash());
        c.push_back(extensions::makeChassisFlex());
        c.push_back(extensions::makeCarriageRebound());
        c.push_back(extensions::makeTireProgressive());
        c.push_back(extensions::makeCabinMountNonlinear());
        c.push_back(extensions::makeObstacleEdge());
        c.push_back(extensions::makeTyreLiftoff());
        return c;
    }();
    return catalogue;
}

double contactFrequency_hz(double stiffness_N_per_m, double mass_kg) {
    return std::sqrt(stiffness_N_per_m / mass_kg) / (2 * M_PI);
}

const ModelExtension& findExtension(const std::string& id) {
    std::string known;
    for (const auto& e : extensionCatalogue()) {
        if (e->id() == id) return *e;
        known += (known.empty() ? "" : ", ") + e->id();
    }
    throw InputError("unknown extension \"" + id + "\" (known: " + known + ")");
}

ExtensionSetting parseExtensionSetting(const std::string& text) {
    ExtensionSetting s;
    const auto colon = text.find(':');
    s.id = text.substr(0, colon);
    findExtension(s.id);
    if (colon == std::string::npos) return s;
    std::stringstream rest(text.substr(colon + 1));
    std::string item;
    while (std::getline(rest, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--extension " + text + ": expected key=value, got \"" + item + "\"");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        try {
            std::size_t used = 0;
            s.values[key] = std::stod(value, &used);
            if (used != value.size()) throw std::invalid_argument(value);
        } catch (const std::exception&) {
            throw InputError("--extension " + text + ": " + key + " = \"" + value + "\" is not a number");
        }
    }
    return s;
}

void applyExtensions(VehicleSpec& spec, const std::vector<ExtensionSetting>& settings, const std::string& where) {
    for (const ExtensionSetting& setting : settings) {
        const ModelExtension& ext = findExtension(setting.id);
        // parameters() returns a new vector each call: keep one, `param` points into it.
        const std::vector<ExtensionParameter> parameters = ext.parameters();
        std::map<std::string, double> values;
        for (const auto& p : parameters) values[p.name] = p.defaultValue;
        for (const auto& [key, value] : setting.values) {
            const ExtensionParameter* param = nullptr;
            for (const auto& p : parameters)
                if (p.name == key) param = &p;
            std::ostringstream msg;
            if (!param) {
                msg << where << ": extension " << setting.id << " has no parameter \"" << key << "\" (parameters:";
                for (const auto& p : parameters) msg << " " << p.name;
                msg << ")";
                throw InputError(msg.str());
            }
            if (!(value >= param->lower && value <= param->upper)) {
                msg << where << ": extension " << setting.id << "." << key << " = " << value
                    << " is outside the expected range [" << param->lower << ", " << param->upper << "]";
                throw InputError(msg.str());
            }
            values[key] = value;
        }
        ext.apply(spec, values);
        spec.extensions.push_back({setting.id, values});
    }
    if (!settings.empty()) validateVehicleSpec(spec);
}

namespace extensions {

JointSpec& jointOf(VehicleSpec& spec, const std::string& body, const std::string& extension) {
    for (auto& j : spec.joints)
        if (j.child == body) return j;
    throw InputError(spec.file + ": extension " + extension + " acts on a body named \"" + body +
                     "\", which this vehicle does not have");
}

BushingSpec& freeJointWithBushing(VehicleSpec& spec, JointSpec& joint, const BushingLawSpec& law) {
    BushingSpec b;
    b.name = joint.name + "_bushing";
    b.parent = joint.parent;
    b.child = joint.child;
    b.location_m = joint.location_m;
    b.law = law;
    b.load_name = joint.load_name;
    joint.load_name.clear();
    joint.type = JointType::Free;
    spec.bushings.push_back(b);
    return spec.bushings.back();
}

}  // namespace extensions
}  // namespace forkbench

namespace forkbench::extensions {

double assemblyMass_kg(const VehicleSpec& spec, const std::string& body) {
    std::set<std::string> members = {body};
    for (bool grew = true; grew;) {
        grew = false;
        auto take = [&](const std::string& parent, const std::string& child) {
            if (members.count(parent) && !members.count(child) && child != "chassis") grew = members.insert(child).second;
        };
        for (const auto& j : spec.joints) take(j.parent, j.child);
        for (const auto& b : spec.bushings) take(b.parent, b.child);
    }
    double m = 0;
    for (const auto& b : spec.bodies)
        if (members.count(b.name)) m += b.mass.mass_kg;
    return m;
}

std::vector<std::string> sensorChannels(const std::string& sensor, bool vertical, bool foreAft) {
    std::vector<std::string> out;
    if (sensor.empty()) return out;
    if (vertical) out.push_back(sensor + "_az");
    if (foreAft) out.push_back(sensor + "_ax");
    return out;
}

std::vector<std::string> hubChannels(const TestDefinition& test, HubAxle axle, bool vertical, bool foreAft) {
    const std::vector<std::string> hubs = axle == HubAxle::Front  ? test.front_sensors
                                          : axle == HubAxle::Rear ? test.rear_sensors
                                                                  : test.hubSensors();
    std::vector<std::string> out;
    for (const std::string& hub : hubs)
        for (const std::string& c : sensorChannels(hub, vertical, foreAft)) out.push_back(c);
    return out;
}

std::vector<SignatureWindow> bothImpacts(double before_s, double ringing_s) {
    return {{SignatureAnchor::FrontImpact, before_s, ringing_s, false},
            {SignatureAnchor::RearImpact, before_s, ringing_s, false}};
}

ExtensionSignature flightSignature(const TestDefinition& test, std::vector<std::string> effectParameters,
                                   const std::string& what) {
    ExtensionSignature s;
    s.channels = hubChannels(test, HubAxle::Both, true, false);
    s.windows = bothImpacts(0.02, 0.05);
    s.low_hz = 0;
    s.high_hz = kKnockBandFloor_hz;
    s.effectParameters = std::move(effectParameters);
    s.why = what + ": the hubs' vertical channels, each impact to 50 ms after its landing, below " +
            formatSignificant(kKnockBandFloor_hz, 2) + " Hz";
    return s;
}

ExtensionSignature knockSignature(std::vector<std::string> channels, double kLower, double kUpper, double mass_kg,
                                  std::vector<std::string> effectParameters, const std::string& what) {
    ExtensionSignature s;
    s.channels = std::move(channels);
    // 20 ms before each impact (the runs' alignment and the zero-phase filters' pre-ring),
    // 150 ms after the landing (a knock's ringing before the high band falls back to the
    // run-up's level, DiagnosisSettings::burstSpan_s).
    s.windows = bothImpacts(0.02, 0.15);
    const double fLower = contactFrequency_hz(kLower, mass_kg), fUpper = contactFrequency_hz(kUpper, mass_kg);
    s.low_hz = std::max(kKnockBandFloor_hz, fLower);
    s.high_hz = 3 * fUpper;
    s.effectParameters = std::move(effectParameters);
    s.why = what + ": " + formatSignificant(mass_kg, 3) + " kg on a contact of " + formatSignificant(kLower, 2) +
            " to " + formatSignificant(kUpper, 2) + " N/m rings at " + formatSignificant(fLower, 3) + " to " +
            formatSignificant(fUpper, 3) + " Hz; its pulses spread up to 3 f_c = " + formatSignificant(s.high_hz, 3) +
            " Hz, and above the body modes (" + formatSignificant(kKnockBandFloor_hz, 2) +
            " Hz) only a knock puts energy there: the band " + formatSignificant(s.low_hz, 3) + " Hz to " +
            formatSignificant(s.high_hz, 3) + " Hz (the rig's low-pass closing it), at each impact from its lift-off " +
            "to 150 ms after its landing";
    return s;
}

}  // namespace forkbench::extensions

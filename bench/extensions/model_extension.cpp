#include "bench/extensions/model_extension.h"

#include "bench/extensions/catalogue.h"
#include "common/errors.h"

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

// tire_progressive: the solid tyre's vertical characteristic is not of the nominal
// IMPACT shape K p^1.5. A different exponent is fitted with the static deflection held:
// K is rescaled so each contact carries its static load at the same deflection, so the
// extension changes the curve's shape (progressivity), not the truck's ride height.
#include "bench/extensions/catalogue.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>

#include <cmath>

namespace forkbench::extensions {
namespace {

class TireProgressive : public ModelExtension {
public:
    std::string id() const override { return "tire_progressive"; }
    std::string description() const override {
        return "a more progressive solid-tyre load-deflection curve than the nominal K p^1.5";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"exponent", 2.2, 1.0, 3.0, false, "exponent m of F = K p^m (nominal 1.5), static deflection kept"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec& base) const override {
        // The base law's own exponent (the front axle's ground contact).
        for (const auto& [axle, laws] : base.contacts)
            if (laws.ground.normal_law == NormalLaw::Impact) return {{"exponent", laws.ground.exponent}};
        return {};
    }
    ExtensionSignature signature(const VehicleSpec&, const TestDefinition& test) const override {
        // The load-deflection curve sets the impact pulses' heights and how long an axle flies.
        return flightSignature(test, {"exponent"}, "the tyre's load-deflection curve: pulse heights and flight times");
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        const double m = v.at("exponent");
        for (auto& [axle, laws] : spec.contacts) {
            const WheelStationSpec* station = nullptr;
            for (const auto& s : spec.stations)
                if (s.axle == axle) station = &s;
            if (!station) continue;
            const double load = spec.estimateStaticTyreLoad_N(*station);
            for (ContactLawSpec* law : {&laws.ground, &laws.obstacle}) {
                const double staticDeflection = std::pow(load / law->stiffness_N_per_m_pow, 1.0 / law->exponent);
                law->stiffness_N_per_m_pow = load / std::pow(staticDeflection, m);
                law->exponent = m;
            }
        }
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeTireProgressive() { return std::make_unique<TireProgressive>(); }
}  // namespace forkbench::extensions

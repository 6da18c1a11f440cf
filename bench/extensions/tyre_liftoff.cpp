// tyre_liftoff: the B-train trailer study's finding. A model that imposes the road
// profile on the tyres as a displacement cannot lose contact; moving the excitation into
// unilateral contacts under the tyres lets the wheels lift off and fly ballistically.
#include "bench/extensions/catalogue.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>

namespace forkbench::extensions {
namespace {

class TyreLiftoff : public ModelExtension {
public:
    std::string id() const override { return "tyre_liftoff"; }
    std::string description() const override {
        return "the tyres can lift off: unilateral tyre contacts instead of an imposed road displacement";
    }
    std::vector<ExtensionParameter> parameters() const override { return {}; }
    void apply(VehicleSpec& spec, const std::map<std::string, double>&) const override { spec.excitation = Excitation::Contact; }
    /// Only a base model with imposed excitation lacks lift-off.
    ExtensionSignature signature(const VehicleSpec&, const TestDefinition& test) const override {
        // A tyre that can leave the road lets the axle fly.
        return flightSignature(test, {}, "the axles' flight");
    }
    std::optional<std::string> whyNotApplicable(const VehicleSpec& base, const TestDefinition&) const override {
        if (base.excitation == Excitation::Imposed) return std::nullopt;
        return "the base model's excitation is " + toString(base.excitation) + " (lift-off is possible already)";
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeTyreLiftoff() { return std::make_unique<TyreLiftoff>(); }
}  // namespace forkbench::extensions

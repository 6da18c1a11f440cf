// cabin_mount_nonlinear: the conical elastomeric cabin bearings stiffen progressively
// (the study kept their linear datasheet values and names them as a suspect).
#include "bench/extensions/catalogue.h"

#include "common/errors.h"

namespace forkbench::extensions {
namespace {

class CabinMountNonlinear : public ModelExtension {
public:
    std::string id() const override { return "cabin_mount_nonlinear"; }
    std::string description() const override {
        return "progressive (stiffening) elastomeric cabin bearings instead of linear ones";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"reference_deflection_m", 0.006, 0.001, 0.05, true,
                 "deflection at which the stiffness has doubled: k(d) = k (1 + (d/d_ref)^2)"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec&) const override {
        return {{"reference_deflection_m", 0.05}};  // doubling at 50 mm: linear over the bearings' travel
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        int changed = 0;
        for (auto& b : spec.bushings)
            if (b.child == "cabin" && b.law.law == BushingLawType::Linear) {
                b.law.law = BushingLawType::Progressive;
                b.law.progressive_reference_m = v.at("reference_deflection_m");
                ++changed;
            }
        if (changed == 0)
            throw InputError(spec.file + ": extension " + id() + " needs linear bushings whose child is \"cabin\"");
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeCabinMountNonlinear() { return std::make_unique<CabinMountNonlinear>(); }
}  // namespace forkbench::extensions

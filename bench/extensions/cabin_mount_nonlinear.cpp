// cabin_mount_nonlinear: the conical elastomeric cabin bearings stiffen progressively
// (the study kept their linear datasheet values and names them as a suspect).
#include "bench/extensions/catalogue.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>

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
    ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const override {
        // The cabin on its bearings: f_cab = sqrt(k_z / m) / 2 pi from the linear mounts;
        // stiffened to twice at d_ref it rings at sqrt(2) f_cab, and a progressive spring's
        // third harmonic reaches 3 sqrt(2) f_cab. The seat channels, five of its periods after
        // each landing.
        double kz = 0;
        for (const auto& b : base.bushings)
            if (b.child == "cabin") kz += b.law.stiffness_translation_N_per_m[2];
        const double m = assemblyMass_kg(base, "cabin");
        const double f = kz > 0 && m > 0 ? contactFrequency_hz(kz, m) : 10.0;
        ExtensionSignature s;
        s.channels = sensorChannels(test.cabin_sensor, true, true);
        s.windows = bothImpacts(0.02, 5.0 / f);
        s.low_hz = f;
        s.high_hz = 3 * std::sqrt(2.0) * f;
        s.effectParameters = {"reference_deflection_m"};
        s.why = "the cabin (" + formatSignificant(m, 3) + " kg) on mounts of " + formatSignificant(kz, 3) +
                " N/m vertically rings at " + formatSignificant(f, 3) + " Hz, stiffened up to " +
                formatSignificant(std::sqrt(2.0) * f, 3) + " Hz with harmonics to " + formatSignificant(s.high_hz, 3) +
                " Hz: the seat channels, five periods after each landing";
        return s;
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

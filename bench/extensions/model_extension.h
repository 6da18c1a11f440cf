#pragma once
/// Candidate model extensions: each a physically named, small change to the base model
/// with few parameters and bounds, switchable from the command line
/// (`--extension ID[:key=value,...]`) and from the vehicle file ("extensions"). An
/// extension edits the VehicleSpec before the model is built, so everything downstream
/// (equilibrium, modes, sensors, loads, calibration) sees an ordinary vehicle.
#include "bench/vehicle_spec.h"
#include "common/test_definition.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

struct ExtensionParameter {
    std::string name;          ///< key, with its unit: "gap_m"
    double defaultValue = 0;
    double lower = 0, upper = 0;
    bool logScale = false;     ///< calibrate in log space (stiffnesses, dampings)
    std::string description;
};

class ModelExtension {
public:
    virtual ~ModelExtension() = default;
    virtual std::string id() const = 0;
    /// The physical cause in one sentence (what the diagnosis names).
    virtual std::string description() const = 0;
    virtual std::vector<ExtensionParameter> parameters() const = 0;
    /// Values at which the extended model (nearly) reproduces `base`: a stiffness at its
    /// upper bound, no play, the base law's own exponent. A nested fit starts there, so an
    /// extension never fits worse than the model it extends. Parameters missing from the
    /// map have no neutral value (their default is used).
    virtual std::map<std::string, double> neutralValues(const VehicleSpec& base) const { return {}; }
    /// Edits `spec`; `values` holds every parameter (defaults filled in, ranges checked).
    /// @throws InputError if the vehicle lacks what the extension acts on.
    virtual void apply(VehicleSpec& spec, const std::map<std::string, double>& values) const = 0;
    /// Why the extension cannot change `base` on `test` (the diagnosis then skips it as a
    /// candidate and says so), or nothing if it applies. Default: it applies.
    virtual std::optional<std::string> whyNotApplicable(const VehicleSpec& base, const TestDefinition& test) const {
        (void)base;
        (void)test;
        return std::nullopt;
    }
    bool appliesTo(const VehicleSpec& base, const TestDefinition& test) const { return !whyNotApplicable(base, test); }
};

/// Every extension, in a fixed order.
const std::vector<std::unique_ptr<ModelExtension>>& extensionCatalogue();
/// @throws InputError listing the known ids.
const ModelExtension& findExtension(const std::string& id);

/// "id" or "id:key=value,key=value" (the --extension syntax). @throws InputError.
ExtensionSetting parseExtensionSetting(const std::string& text);
/// Fills defaults, checks names and ranges (quoting `where`), applies in order and
/// records the settings in spec.extensions. @throws InputError.
void applyExtensions(VehicleSpec& spec, const std::vector<ExtensionSetting>& settings, const std::string& where);

}  // namespace forkbench

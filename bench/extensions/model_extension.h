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

/// Where a window of a signature starts: the front or the rear axle's impact on the obstacle.
enum class SignatureAnchor { FrontImpact, RearImpact };

/// A time window of a signature, relative to the test's impacts and to the measured
/// free-fall plateaus: it opens `before_s` before the anchor's impact and closes `ringing_s`
/// after the last measured free-fall plateau of that axle's hubs that begins before the
/// other axle's impact (or the compared window's end): the axle lifts off, flies and lands,
/// which unloads and reloads every joint on the way; without a plateau it closes
/// `ringing_s` after the impact. `untilEnd`: it stays open to the compared window's end (a
/// mode that rings through the record).
struct SignatureWindow {
    SignatureAnchor anchor = SignatureAnchor::FrontImpact;
    double before_s = 0.02;
    double ringing_s = 0.15;
    bool untilEnd = false;
    /// > 0: it closes this long after the impact instead, flight or not (an effect of the
    /// impact itself).
    double length_s = 0;
};

/// Where an extension's effect lives in the record, declared before any fit from its own
/// physics at its bounds and never from fitted values (diagnosis_signature.h compares it).
struct ExtensionSignature {
    std::vector<std::string> channels;      ///< the channels nearest the joint or mode
    std::vector<SignatureWindow> windows;   ///< their union
    double low_hz = 0;                      ///< the band, [low_hz, high_hz]
    double high_hz = 0;                     ///< 0: up to the rig's low-pass
    /// The parameters that carry the effect: one fitted at the bound opposite its neutral
    /// value (a play at its widest, a stiffness at its soft end) marks the candidate as
    /// absorbing a base-model error rather than showing its effect.
    std::vector<std::string> effectParameters;
    std::string why;                        ///< the derivation, in words and numbers
};

/// A knock's band: a contact of stiffness k between masses of reduced mass m rings at
/// f_c = sqrt(k / m) / 2 pi and its half-sine pulse of length 1 / (2 f_c) spreads its
/// energy up to the main lobe's first zero, 3 f_c; it is told from the body's own motion
/// only above the body modes (kKnockBandFloor_hz). So the band is [max(floor, f_c(k_lower)),
/// 3 f_c(k_upper)], the rig's low-pass closing it.
inline constexpr double kKnockBandFloor_hz = 40.0;
double contactFrequency_hz(double stiffness_N_per_m, double mass_kg);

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
    /// Where its effect lives on `base` (masses and layout from the vehicle, frequencies
    /// from the parameter bounds).
    virtual ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const = 0;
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

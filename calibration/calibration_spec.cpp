#include "calibration/calibration_spec.h"

#include "bench/vehicle_file.h"

#include "calibration/parameter_terms.h"
#include "common/errors.h"
#include "common/message_text.h"
#include "common/json_input.h"
#include "default_calibration_spec.h"  // generated from data/calibration/published.json

#include <set>
#include <sstream>

namespace forkbench {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

std::optional<double> optionalNumber(const JsonObject& o, const std::string& key, double lower, double upper) {
    if (!o.has(key)) return std::nullopt;
    return o.getNumber(key, lower, upper);
}

ParameterSpec readParameter(const JsonObject& o) {
    ParameterSpec p;
    p.field = o.path();
    p.name = o.getString("name");
    const bool position = parseParameterName(p.name, o.where("name")).isPosition();
    p.lower = optionalNumber(o, "lower", -1e300, 1e300);
    p.upper = optionalNumber(o, "upper", -1e300, 1e300);
    p.lowerFactor = optionalNumber(o, "lower_factor", 0.0, 1e300);
    p.upperFactor = optionalNumber(o, "upper_factor", 0.0, 1e300);
    p.lowerOffset = optionalNumber(o, "lower_offset", -1e300, 1e300);
    p.upperOffset = optionalNumber(o, "upper_offset", -1e300, 1e300);
    for (const std::string side : {"lower", "upper"}) {
        const bool lower = side == "lower";
        const int given = (lower ? p.lower : p.upper).has_value() + (lower ? p.lowerFactor : p.upperFactor).has_value() +
                          (lower ? p.lowerOffset : p.upperOffset).has_value();
        if (position && (lower ? p.lowerFactor : p.upperFactor))
            throw InputError(o.where(side + "_factor") + ": \"" + p.name +
                             "\" is a position: give " + quoteForMessage(side) + " (absolute, m) or \"" + side +
                             "_offset\" (from the vehicle file's value, m), not a factor");
        if (!position && (lower ? p.lowerOffset : p.upperOffset))
            throw InputError(o.where(side + "_offset") + ": offsets are for positions (mass.<body>.<part>.<x|z>); give \"" +
                             side + "\" or \"" + side + "_factor\"");
        if (given > 1)
            throw InputError(o.where(side) + ": give either " + quoteForMessage(side) + " or \"" + side + "_" +
                             (position ? "offset" : "factor") + "\", not both");
        if (given == 0)
            throw InputError(o.where(side) + ": required field is missing (or \"" + side + "_" +
                             (position ? "offset" : "factor") + "\")");
    }
    if (p.lowerFactor && !(*p.lowerFactor > 0))
        throw InputError(o.where("lower_factor") + ": value 0 must be positive");
    if (p.lower && p.upper && *p.lower > *p.upper) {
        std::ostringstream msg;
        msg << o.where("lower") << ": lower " << *p.lower << " is greater than upper " << *p.upper;
        throw InputError(msg.str());
    }
    if (p.lowerFactor && p.upperFactor && *p.lowerFactor > *p.upperFactor) {
        std::ostringstream msg;
        msg << o.where("lower_factor") << ": lower_factor " << *p.lowerFactor << " is greater than upper_factor "
            << *p.upperFactor;
        throw InputError(msg.str());
    }
    if (p.lowerOffset && p.upperOffset && *p.lowerOffset > *p.upperOffset) {
        std::ostringstream msg;
        msg << o.where("lower_offset") << ": lower_offset " << *p.lowerOffset << " is greater than upper_offset "
            << *p.upperOffset;
        throw InputError(msg.str());
    }
    const std::string scale = o.getChoice("scale", {"log", "linear"}, position ? "linear" : "log");
    if (position && scale == "log")
        throw InputError(o.where("scale") + ": " + quoteForMessage(p.name) + " is a position (any sign): its scale is \"linear\"");
    p.scale = scale == "log" ? ParameterScale::Log : ParameterScale::Linear;
    o.allow("description");
    o.rejectUnknownKeys();
    return p;
}

}  // namespace

ParameterName parseParameterName(const std::string& name, const std::string& where) {
    const std::vector<std::string> parts = split(name, '.');
    ParameterName n;
    n.kind = parts[0];
    const bool contactTerm = parts.size() == 4 && (findTerm(kContactTerms, parts[3]) || findTerm(kContactAliases, parts[3]));
    if (parts.size() == 4 && parts[0] == "contact" && findTerm(kContactSurfaces, parts[2]) && contactTerm &&
        !parts[1].empty()) {
        n.axle = parts[1];
        n.surface = parts[2];
        n.term = parts[3];
        return n;
    }
    if (parts.size() == 3 && parts[0] == "hub" && findTerm(kHubTerms, parts[2]) && !parts[1].empty()) {
        n.axle = parts[1];
        n.term = parts[2];
        return n;
    }
    if (parts[0] == "mass" && parts.size() >= 3 && !parts[1].empty()) {
        const MassTerm* term = findTerm(kMassTerms, parts.back());
        const bool part = parts.size() == 4 && !parts[2].empty();
        if (term && term->partTerm == part && parts.size() <= 4) {
            n.body = parts[1];
            n.part = part ? parts[2] : "";
            n.term = parts.back();
            return n;
        }
    }
    throw InputError(where + ": unknown parameter " + quoteForMessage(name) + " (expected contact.<axle>.<" +
                     termNames(kContactSurfaces) + ">.<" + termNames(kContactTerms) + "|" +
                     termNames(kContactAliases) + ">, hub.<axle>.<" + termNames(kHubTerms) + ">, mass.<body>.<part>.<" +
                     massTermNames(true) + "> or mass.<body>.<" + massTermNames(false) + ">)");
}

namespace {
CalibrationSpec parseCalibrationSpec(const nlohmann::json& doc, const std::string& path) {
    const JsonObject root(doc, path, "");
    CalibrationSpec spec;
    spec.file = path;
    spec.description = root.getString("description", "");
    root.allow("note");
    std::set<std::string> names;
    for (const JsonObject& o : root.getObjectArray("parameters")) {
        ParameterSpec p = readParameter(o);
        if (!names.insert(p.name).second)
            throw InputError(o.where("name") + ": duplicate parameter " + quoteForMessage(p.name));
        spec.parameters.push_back(std::move(p));
    }
    if (spec.parameters.empty()) throw InputError(root.where("parameters") + ": at least one parameter is needed");
    if (root.has("include_vehicle_unknowns")) spec.includeVehicleUnknowns = root.getBool("include_vehicle_unknowns");

    if (auto t = root.findObject("tolerances")) {
        spec.tolerances.pk1_pct = t->getNumber("pk1_pct", spec.tolerances.pk1_pct, 1e-6, 1e3);
        spec.tolerances.pk2_pct = t->getNumber("pk2_pct", spec.tolerances.pk2_pct, 1e-6, 1e3);
        spec.tolerances.pitch_pct = t->getNumber("pitch_pct", spec.tolerances.pitch_pct, 1e-6, 1e3);
        t->rejectUnknownKeys();
    }
    if (auto o = root.findObject("optimiser")) {
        OptimiserSpec& s = spec.optimiser;
        s.pk2ConstraintTolerance_pct =
            o->getNumber("pk2_constraint_tolerance_pct", s.pk2ConstraintTolerance_pct, 1e-6, 1e3);
        s.pitchConstraintTolerance_pct =
            o->getNumber("pitch_constraint_tolerance_pct", s.pitchConstraintTolerance_pct, 1e-6, 1e3);
        s.pk1ConstraintTolerance_pct =
            o->getNumber("pk1_constraint_tolerance_pct", s.pk1ConstraintTolerance_pct, 1e-6, 1e3);
        if (o->has("max_evaluations")) s.maxEvaluations = o->getInteger("max_evaluations", 1, 1000000000);
        s.initialStep = o->getNumber("initial_step", s.initialStep, 1e-6, 10.0);
        s.xTolerance = o->getNumber("x_tolerance", s.xTolerance, 1e-12, 1.0);
        s.finiteDifferenceStep = o->getNumber("finite_difference_step", s.finiteDifferenceStep, 1e-8, 1.0);
        s.stopPk1Error_pct = o->getNumber("stop_pk1_error_pct", s.stopPk1Error_pct, 0.0, 100.0);
        if (o->has("population")) s.population = o->getInteger("population", 0, 1000000);
        if (o->has("multistart_samples")) s.multistartSamples = o->getInteger("multistart_samples", 0, 1000000);
        if (o->has("multistart_starts")) s.multistartStarts = o->getInteger("multistart_starts", 1, 1000);
        if (o->has("seed")) s.seed = static_cast<std::uint64_t>(o->getInteger("seed", 0, 2147483647));
        o->rejectUnknownKeys();
    }
    if (auto o = root.findObject("signal")) {
        SignalObjectiveSpec& s = spec.signal;
        if (o->has("channels")) s.channels = o->getStringArray("channels");
        if (s.channels.empty()) throw InputError(o->where("channels") + ": at least one channel is needed");
        s.beginAfterFrontImpact_s = o->getNumber("begin_after_front_impact_s", s.beginAfterFrontImpact_s, -10.0, 10.0);
        s.endAfterRearImpact_s = o->getNumber("end_after_rear_impact_s", s.endAfterRearImpact_s, -10.0, 10.0);
        o->rejectUnknownKeys();
    }
    if (auto o = root.findObject("record")) {
        RecordObjectiveSpec& s = spec.record;
        if (o->has("channels")) s.channels = o->getStringArray("channels");
        if (s.channels.empty()) throw InputError(o->where("channels") + ": at least one channel is needed");
        s.beginAfterFrontImpact_s = o->getNumber("begin_after_front_impact_s", s.beginAfterFrontImpact_s, -10.0, 10.0);
        s.endAfterRearImpact_s = o->getNumber("end_after_rear_impact_s", s.endAfterRearImpact_s, -10.0, 10.0);
        s.lowpass_hz = o->getNumber("lowpass_hz", s.lowpass_hz, 0.1, 1e4);
        if (o->has("lowpass_order")) s.lowpassOrder = o->getInteger("lowpass_order", 1, 10);
        s.residualStep_s = o->getNumber("residual_step_s", s.residualStep_s, 1e-5, 1.0);
        s.pk1Tolerance_pct = o->getNumber("pk1_tolerance_pct", s.pk1Tolerance_pct, 1e-3, 100.0);
        s.pk2Tolerance_pct = o->getNumber("pk2_tolerance_pct", s.pk2Tolerance_pct, 1e-3, 100.0);
        s.pitchTolerance_pct = o->getNumber("pitch_tolerance_pct", s.pitchTolerance_pct, 1e-3, 100.0);
        s.bounceTolerance_pct = o->getNumber("bounce_tolerance_pct", s.bounceTolerance_pct, 1e-3, 100.0);
        s.recordWeight = o->getNumber("record_weight", s.recordWeight, 0.0, 1e6);
        s.featureWeight = o->getNumber("feature_weight", s.featureWeight, 0.0, 1e6);  // 0: 1 / sqrt(N)
        s.highBandWeight = o->getNumber("high_band_weight", s.highBandWeight, 0.0, 1e6);  // 0: no high band
        s.highBandSplit_hz = o->getNumber("high_band_split_hz", s.highBandSplit_hz, 1.0, 1e4);
        s.highBandStep_s = o->getNumber("high_band_step_s", s.highBandStep_s, 1e-4, 1.0);
        if (o->has("high_band_fore_aft")) s.highBandForeAft = o->getBool("high_band_fore_aft");
        if (o->has("max_iterations")) s.maxIterations = o->getInteger("max_iterations", 1, 10000);
        if (o->has("broyden_updates")) s.broydenUpdates = o->getInteger("broyden_updates", 0, 1000);
        s.functionTolerance = o->getNumber("function_tolerance", s.functionTolerance, 1e-12, 1.0);
        s.parameterTolerance = o->getNumber("parameter_tolerance", s.parameterTolerance, 1e-12, 1.0);
        o->rejectUnknownKeys();
    }
    if (auto o = root.findObject("identifiability")) {
        IdentifiabilitySpec& s = spec.identifiability;
        s.relativeSingularValue = o->getNumber("relative_singular_value", s.relativeSingularValue, 0.0, 1.0);
        s.minSensitivity = o->getNumber("min_sensitivity", s.minSensitivity, 0.0, 1e6);
        o->rejectUnknownKeys();
    }
    root.rejectUnknownKeys();
    return spec;
}
}  // namespace

CalibrationSpec readCalibrationSpec(const std::string& path) { return parseCalibrationSpec(readJsonFile(path), path); }

CalibrationSpec readCalibrationSpecText(const std::string& text, const std::string& file) {
    return parseCalibrationSpec(parseJsonText(text, file), file);
}

const std::string& defaultCalibrationSpecText() {
    static const std::string text = kDefaultCalibrationSpecJson;
    return text;
}

CalibrationSpec readDefaultCalibrationSpec() {
    return readCalibrationSpecText(defaultCalibrationSpecText(), kDefaultCalibrationSpecName);
}

void appendVehicleUnknowns(CalibrationSpec& spec, const std::string& vehicleFile) {
    if (!spec.includeVehicleUnknowns) return;
    const nlohmann::json doc = readVehicleJsonInlined(vehicleFile);
    const JsonObject root(doc, vehicleFile, "");
    std::set<std::string> names;
    for (const ParameterSpec& p : spec.parameters) names.insert(p.name);
    for (const JsonObject& o : root.getObjectArray("calibration_unknowns", false)) {
        o.allow("source");
        ParameterSpec p = readParameter(o);
        if (names.insert(p.name).second) spec.parameters.push_back(std::move(p));
    }
}

const std::string& defaultRecordCalibrationSpecText() {
    static const std::string text = kDefaultRecordSpecJson;
    return text;
}

CalibrationSpec readDefaultRecordCalibrationSpec() {
    return readCalibrationSpecText(defaultRecordCalibrationSpecText(), kDefaultRecordSpecName);
}

}  // namespace forkbench

#include "diagnosis/diagnosis_base_parameters.h"
#include "common/errors.h"
#include "common/json_input.h"

#include "default_base_parameters.h"  // generated from data/diagnosis/base-parameters*.json

namespace forkbench {

CalibrationSpec diagnosisBaseParameters(bool fast) {
    CalibrationSpec spec;
    spec.file = "diagnosis base parameters";
    auto add = [&](const char* text, const char* name) {
        for (ParameterSpec p : readCalibrationSpecText(text, name).parameters) {
            p.field = p.name;  // ParameterMap's messages: "diagnosis base parameters: <name>"
            spec.parameters.push_back(p);
        }
    };
    add(kDiagnosisBaseParametersJson, kDiagnosisBaseParametersName);
    if (!fast) add(kDiagnosisFullOnlyParametersJson, kDiagnosisFullOnlyParametersName);
    return spec;
}

std::optional<VehicleCalibrationRecord> readVehicleCalibrationRecord(const nlohmann::json& vehicleJson,
                                                                     const std::string& file) {
    const JsonObject root(vehicleJson, file, "");
    const std::optional<JsonObject> section = root.findObject("calibration");
    if (!section) return std::nullopt;
    VehicleCalibrationRecord r;
    section->allow("by");
    r.objective = section->getString("objective");
    r.algorithm = section->getString("algorithm");
    r.test = section->getString("test", "");
    r.identified.file = r.notIdentified.file = file + ": calibration";
    const std::vector<JsonObject> rows = section->getObjectArray("parameters");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const JsonObject& o = rows[i];
        ParameterSpec p;
        p.name = o.getString("name");
        p.field = "calibration.parameters[" + std::to_string(i) + "] (" + p.name + ")";
        p.lower = o.getNumber("lower");
        p.upper = o.getNumber("upper");
        if (!(*p.lower <= *p.upper))
            throw InputError(o.where("lower") + ": " + std::to_string(*p.lower) + " above upper " +
                             std::to_string(*p.upper));
        p.scale = o.getChoice("scale", {"log", "linear"}) == "log" ? ParameterScale::Log : ParameterScale::Linear;
        o.allow("value");  // the file's own field holds it; the map reads it from there
        (o.getBool("identified") ? r.identified : r.notIdentified).parameters.push_back(p);
        o.rejectUnknownKeys();
    }
    section->rejectUnknownKeys();
    return r;
}

}  // namespace forkbench

#include "campaign/campaign_case.h"

#include "bench/vehicle_file.h"
#include "calibration/evaluation_cache.h"
#include "common/errors.h"
#include "common/json_input.h"
#include "common/number_format.h"

#include <filesystem>

namespace forkbench {

namespace {

namespace fs = std::filesystem;

/// test.json with the case's test fields written in; readTestDefinitionText checks it again.
nlohmann::json overriddenTestJson(const CampaignCase& c, const std::string& where) {
    nlohmann::json t = readJsonFile((fs::path(c.testFolder) / "test.json").string());
    for (const NamedValue& v : c.testOverrides) {
        const std::string field = where + ".overrides." + v.name;
        if (v.name == "speed_kmh") {
            if (!(v.value > 0 && v.value <= 40))
                throw InputError(field + ": " + formatNumber(v.value) + " km/h, expected (0, 40]");
            const double old = t.value("speed_kmh", 0.0);
            // The run is aligned on the front impact: the obstacle moves with the speed so
            // that the front axle still meets it front_impact_time_s into the record.
            if (old > 0 && t.contains("obstacle") && t["obstacle"].contains("x_position_m") &&
                t["obstacle"]["x_position_m"].is_number())
                t["obstacle"]["x_position_m"] = t["obstacle"]["x_position_m"].get<double>() * v.value / old;
            t["speed_kmh"] = v.value;
        } else if (v.name == "payload.mass_kg") {
            if (!t.contains("payload") || !t["payload"].is_object())
                throw InputError(field + ": the test carries no payload (" + c.testFolder + "/test.json: payload)");
            const double old = t["payload"].value("mass_kg", 0.0);
            if (!(v.value > 0) || !(old > 0))
                throw InputError(field + ": " + formatNumber(v.value) + " kg, expected above 0");
            // The same load, denser: its inertia about its own centre scales with the mass.
            if (t["payload"].contains("inertia_kgm2") && t["payload"]["inertia_kgm2"].is_array())
                for (auto& i : t["payload"]["inertia_kgm2"])
                    if (i.is_number()) i = i.get<double>() * v.value / old;
            t["payload"]["mass_kg"] = v.value;  // the test reader checks its range
        } else {  // obstacle.height_m
            if (!t.contains("obstacle") || t["obstacle"].value("shape", "") != "trapezoid")
                throw InputError(field + ": only a trapezoid obstacle takes a height (" + c.testFolder + "/test.json)");
            if (!(v.value > 0 && v.value <= 0.2)) throw InputError(field + ": " + formatNumber(v.value) + " m, expected (0, 0.2]");
            t["obstacle"]["height_m"] = v.value;
        }
    }
    return t;
}

}  // namespace

PreparedCase prepareCase(const CampaignCase& c, const std::string& planFile) {
    const std::string where = planFile + ": " + c.field;
    PreparedCase p;
    p.vehicleJson = readVehicleJsonInlined(c.vehicleFile);
    for (const auto& [section, file] : c.sections)
        p.vehicleJson[section] = readJsonFile(subsystemFilePath(c.vehicleFile, file).string());
    p.testJson = overriddenTestJson(c, where);
    try {
        const VehicleSpec read = readVehicleSpecText(p.vehicleJson.dump(), c.vehicleFile);
        p.vehicle = c.overrides.empty() ? read : applyParameterValues(read, c.overrides, where + ".overrides");
        p.test = readTestDefinitionText(p.testJson.dump(), c.testFolder);
    } catch (const InputError& e) {
        const std::string message = e.what();
        throw InputError(message.rfind(planFile, 0) == 0 ? message : where + ": " + message);
    }
    p.inputFingerprint = fingerprintText(caseJson(c, p).dump());
    return p;
}

nlohmann::json caseJson(const CampaignCase& c, const PreparedCase& p) {
    nlohmann::json overrides = nlohmann::json::object();
    for (const auto* list : {&c.overrides, &c.testOverrides})
        for (const NamedValue& v : *list) overrides[v.name] = v.value;
    nlohmann::json sections = nlohmann::json::object();
    for (const auto& [section, file] : c.sections) sections[section] = file;
    return {{"case", c.id},         {"vehicle_file", c.vehicleFile}, {"test_folder", c.testFolder},
            {"sections", sections}, {"overrides", overrides},       {"vehicle", p.vehicleJson},
            {"test", p.testJson}};
}

}  // namespace forkbench

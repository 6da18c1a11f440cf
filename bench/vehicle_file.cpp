#include "bench/vehicle_file.h"

#include "common/errors.h"
#include "common/json_input.h"

namespace forkbench {

bool isSubsystemSection(const std::string& key) {
    for (const char* section : kSubsystemSections)
        if (key == section) return true;
    return false;
}

std::filesystem::path subsystemFilePath(const std::string& entryFile, const std::string& reference) {
    return std::filesystem::path(entryFile).parent_path() / reference;
}

nlohmann::json readVehicleJsonInlined(const std::string& path) {
    nlohmann::json doc = readJsonFile(path);
    if (!doc.is_object()) throw InputError(path + ": expected a JSON object");
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        if (!isSubsystemSection(it.key()) || !it.value().is_string()) continue;
        it.value() = readJsonFile(subsystemFilePath(path, it.value().get<std::string>()).string());
    }
    // Mesh files named by bodies (or their parts) are relative to the file that names them:
    // make them absolute so the inlined document still finds them from any folder.
    if (doc.contains("bodies") && doc["bodies"].is_array()) {
        const nlohmann::json entry = readJsonFile(path);
        const std::filesystem::path dir = std::filesystem::absolute(
            entry["bodies"].is_string() ? subsystemFilePath(path, entry["bodies"].get<std::string>())
                                        : std::filesystem::path(path)).parent_path();
        auto absolutise = [&](nlohmann::json& o) {
            if (o.is_object() && o.contains("mesh") && o["mesh"].is_string())
                o["mesh"] = (dir / o["mesh"].get<std::string>()).lexically_normal().string();
        };
        for (auto& body : doc["bodies"]) {
            absolutise(body);
            if (body.is_object() && body.contains("parts") && body["parts"].is_array())
                for (auto& part : body["parts"]) absolutise(part);
        }
    }
    return doc;
}

}  // namespace forkbench

#pragma once
/// The vehicle file's one rule for subsystem files: a section of the entry file given as a
/// string (not an object or array) names a JSON file beside the entry file that holds the
/// section. The reader (vehicle_spec.cpp) and the writers of standalone vehicle files
/// (calibration, diagnosis) both follow it through this header. See docs/data-format.md.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace forkbench {

/// The sections of a vehicle file that may live in a subsystem file of their own. Other
/// string fields of the entry file ("name", "excitation", ...) are values, not files.
inline constexpr const char* kSubsystemSections[] = {"bodies",         "joints",  "bushings",
                                                     "wheel_stations", "sensors", "tyre_contacts"};

/// True for a key of kSubsystemSections.
bool isSubsystemSection(const std::string& key);

/// The file a section names: `reference` relative to the entry file's folder.
std::filesystem::path subsystemFilePath(const std::string& entryFile, const std::string& reference);

/// The whole vehicle file as one JSON document: sections that name subsystem files are
/// replaced by those files' content, and mesh files named by bodies (or their parts) made
/// absolute, so the result stands alone in any folder. Only the sections of
/// kSubsystemSections are file references.
/// @throws InputError naming the file.
nlohmann::json readVehicleJsonInlined(const std::string& path);

}  // namespace forkbench

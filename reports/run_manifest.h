#pragma once
/// run.json, the record of one `forkbench run` (docs/interface.md): which forkbench made the
/// run folder, from which inputs (each with its SHA-256), and which steps produced which
/// sub-folder. `forkbench report --from DIR` finds the vehicle and the dataset through it.
///
/// ```json
/// {"forkbench_version": "0.1.0", "git_revision": "12eefa0c4d2e", "created_utc": "2025-01-01T12:00:00Z",
///  "vehicle": {"file": "/abs/vehicle.json", "name": "traigo80"},
///  "test": {"folder": "/abs/traigo80-bump-11kmh", "name": "traigo80-bump-11kmh"},
///  "inputs": [{"role": "vehicle", "file": "/abs/vehicle.json", "sha256": "..."}],
///  "steps": [{"name": "simulate", "folder": "simulate", "status": "done", "summary": "...",
///             "wall_time_s": 1.3}],
///  "report": "report.pdf"}
/// ```
/// Paths are absolute, so a report can be made from any working directory. `status` is
/// `done`, `failed` (its computation failed; `summary` says why) or `not_available` (the step
/// has no entry point in this build, or nothing to work on; `summary` says which).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

struct RunInput {
    std::string role;    ///< vehicle, vehicle_section, vehicle_asset, test_definition, measured_average, measured_run
    std::string file;    ///< absolute path
    std::string sha256;  ///< lower-case hex
};

struct RunStep {
    std::string name;    ///< simulate, loads, calibrate, diagnose
    std::string folder;  ///< relative to the run folder
    std::string status;  ///< done, failed or not_available
    std::string summary; ///< the step's one-line summary, or why it did not run
    double wallTime_s = 0;
};

struct RunManifest {
    std::string forkbenchVersion;
    std::string gitRevision;
    std::string createdUtc;     ///< ISO 8601, seconds, "Z"
    std::string vehicleFile, vehicleName;
    std::string testFolder, testName;
    std::vector<RunInput> inputs;
    std::vector<RunStep> steps;
    std::string report = "report.pdf";

    /// The step of that name, or nullptr.
    const RunStep* findStep(const std::string& name) const;
};

/// Every file the run reads, hashed: the vehicle entry file and every file it names (a JSON
/// string naming a file beside the file that holds it: subsystem sections, which are
/// searched in turn, and meshes), the dataset's test.json, average.csv and runs/run_*.csv
/// (or run_*.rsp) in run order. Each file once.
/// @throws InputError naming a file that cannot be read.
std::vector<RunInput> collectRunInputs(const std::string& vehicleFile, const std::string& testFolder,
                                       const std::vector<std::string>& runFiles);

/// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string formatUtcNow();

nlohmann::json makeRunManifestJson(const RunManifest& manifest);

/// Reads `<runFolder>/run.json`. @throws InputError naming run.json and the field.
RunManifest readRunManifest(const std::string& runFolder);

}  // namespace forkbench

#pragma once
/// A measured-layout dataset folder made by the model itself (the calibration's recovery and
/// resume tests): the bundled test.json with a shorter record, and as average.csv the
/// simulated channels of a vehicle with known parameters.
#include "bench/vehicle_spec.h"
#include "measurement/simulation.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <filesystem>
#include <string>

namespace forkbench::synthetic {

inline const std::string kBundledDataset = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";
inline const std::string kBundledVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
/// A calibration spec of two unknowns the bundled record fixes: the front ground-contact
/// stiffness (the low band) and the rear hub's vertical damping (the high band).
inline const char* const kTwoUnknownSpec = R"({"parameters": [
    {"name": "contact.front.ground.K", "lower_factor": 0.25, "upper_factor": 4},
    {"name": "hub.rear.Ctz", "lower_factor": 0.1, "upper_factor": 10}]})";

/// Writes <folder>/test.json (record_length_s replaced, no runs) and <folder>/average.csv
/// simulated with `truth`. Returns the features of the simulation.
inline SimulationOutcome writeModelDataset(const std::string& folder, const VehicleSpec& truth,
                                           double recordLength_s) {
    std::filesystem::create_directories(folder);
    nlohmann::json test = readJsonFile(kBundledDataset + "/test.json");
    test["record_length_s"] = recordLength_s;
    test.erase("runs");
    test["description"] = "synthetic: the model's own channels with known parameters";
    writeJsonFile(folder + "/test.json", test);
    const TestDefinition definition = readTestDefinition(folder);
    SimulationOutcome o = simulateBumpTest(truth, definition);
    writeTimeHistoryCsv(folder + "/average.csv", o.run.channels, false);
    return o;
}

}  // namespace forkbench::synthetic

#pragma once
/// A campaign plan (docs/interface.md, "campaign"; docs/schema/campaign-plan.schema.json):
/// a list of cases, or a design of experiments that makes them. Every case is one run of
/// its test (all of one kind: campaign_run.h): a vehicle file, a test (its test.json), the vehicle's subsystem sections swapped
/// for other files, overrides of calibration parameters (calibration_spec.h names) and of
/// test fields. Paths are relative to the plan's folder.
#include "calibration/parameter_map.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace forkbench {

/// The test fields a case may override: "speed_kmh" (bump and braking; a bump test's
/// obstacle x_position_m scales with it, so the front impact stays at front_impact_time_s),
/// "obstacle.height_m" (trapezoid obstacles) and "payload.mass_kg" (a test with a payload;
/// its inertia scales with the mass, its centre of mass stays).
inline const std::vector<std::string> kCampaignTestFields{"speed_kmh", "obstacle.height_m", "payload.mass_kg"};
bool isCampaignTestField(const std::string& name);

struct CampaignCase {
    std::string id;           ///< the folder name under cases/ and the table's first column
    std::string field;        ///< "cases[2]" or "design" (point 7), for messages
    std::string vehicleFile;  ///< resolved against the plan's folder
    std::string testFolder;
    std::map<std::string, std::string> sections;  ///< section -> file, relative to the vehicle file
    std::vector<NamedValue> overrides;            ///< calibration parameters
    std::vector<NamedValue> testOverrides;        ///< kCampaignTestFields
};

/// A sensitivity study (design method "saltelli", sobol_indices.h): the sampled parameters
/// in design order and the bootstrap of the indices' intervals.
struct SensitivityStudy {
    std::vector<std::string> parameters;
    int baseSamples = 0;
    int bootstrapResamples = 1000;
    std::uint64_t seed = 1;
};

struct CampaignPlan {
    std::string file;
    std::string description;
    std::string method;                  ///< "cases", "grid", "lhs", "sobol" or "saltelli"
    SensitivityStudy sensitivity;        ///< for "saltelli" only
    std::vector<CampaignCase> cases;
    std::vector<std::string> inputNames; ///< every override and test field some case sets, in plan order
};

/// Reads and checks the plan: the keys (unknown ones are typos), the cases' names (unique,
/// letters, digits, '-', '_', '.'), the vehicle files and test folders (they exist), the
/// design's method, samples (grid: 1..1000 levels; saltelli: base samples, N (p + 2) runs; at
/// most 100000 points in all), the bootstrap resamples (saltelli) and
/// parameters (lower < upper, no name twice).
/// @throws InputError naming the file, the field and the value.
CampaignPlan readCampaignPlan(const std::string& path);

}  // namespace forkbench

#pragma once
/// One case of a campaign made ready to run: its vehicle (sections swapped, parameters
/// written in, the mass balance solved) and its test (fields overridden, test.json's checks
/// applied again), and the text that identifies its inputs for --resume.
#include "bench/vehicle_spec.h"
#include "campaign/campaign_plan.h"
#include "common/test_definition.h"

#include <nlohmann/json.hpp>

#include <string>

namespace forkbench {

struct PreparedCase {
    VehicleSpec vehicle;
    TestDefinition test;
    /// The vehicle file as one document (subsystem sections inlined), after the swaps, and the
    /// overridden test.json: case.json records them with the overrides.
    nlohmann::json vehicleJson, testJson;
    /// FNV-1a of the case's whole input (its case.json), as text: a resumed campaign reuses a
    /// finished case only if this matches.
    std::string inputFingerprint;
};

/// @throws InputError naming the plan file, the case's field and the value (an override the
/// vehicle does not have, a value out of range, a test field the obstacle lacks).
PreparedCase prepareCase(const CampaignCase& c, const std::string& planFile);

/// case.json: the case's id, files, sections, overrides, and the documents it ran on.
nlohmann::json caseJson(const CampaignCase& c, const PreparedCase& p);

}  // namespace forkbench

#pragma once
/// A triplex variant of the bundled Traigo 80 for the tests (its mast is a duplex): the lift
/// data data-format.md 2.9c describes for a triplex, on bodies split from the duplex's.
#include "bench/vehicle_file.h"

#include <nlohmann/json.hpp>

#include <string>

namespace forkbench::testing_vehicles {

/// The Traigo 80 with a triplex mast built for the tests: the inner stage's box split into a
/// middle stage (350 kg) sliding in the mast and the inner stage (375 kg) sliding in it, each
/// slide 1.1 m long (3.3 m of lift as the duplex's), the cylinders pushing the middle stage,
/// the inner stage on chains from the mast over the middle stage's sheaves, the carriage on
/// chains from the middle stage over the inner stage's.
inline nlohmann::json triplexTraigoJson(const std::string& traigo80File) {
    nlohmann::json doc = readVehicleJsonInlined(traigo80File);
    for (std::size_t k = 0; k < doc["bodies"].size(); ++k)
        if (doc["bodies"][k]["name"] == "inner_mast") doc["bodies"][k]["parts"][0]["mass_kg"] = 375;
    doc["bodies"].push_back({{"name", "middle_mast"},
                             {"parts",
                              {{{"name", "middle_channels"},
                                {"shape", "box"},
                                {"mass_kg", 350},
                                {"center_m", {0.45, 0, 1.5}},
                                {"size_m", {0.1, 1.2, 2.4}}}}}});
    for (std::size_t k = 0; k < doc["joints"].size(); ++k)
        if (doc["joints"][k]["child"] == "inner_mast") doc["joints"][k]["parent"] = "middle_mast";
    doc["joints"].push_back(
        {{"name", "middle_mast_mount"}, {"type", "weld"}, {"parent", "mast"}, {"child", "middle_mast"}, {"location_m", {0.45, 0, 0.275}}});
    nlohmann::json& l = doc["mast"]["lift"];
    l["model"] = "triplex";
    l["stage_travel_m"] = {-0.005, 1.1};
    l["carriage_travel_m"] = {-0.05, 1.1};
    l["stage_rollers"][1]["on"] = "middle_mast";
    auto chain = [](const char* name, double y) {
        return nlohmann::json{{"name", name}, {"anchor_m", {0.45, y, 0.35}}, {"sheave_m", {0.45, y, 2.65}}, {"stage_m", {0.45, y, 0.45}}};
    };
    l["middle_stage"] = {{"body", "middle_mast"},
                         {"travel_m", {-0.005, 1.1}},
                         {"rollers", {{{"z_m", 0.4}, {"on", "middle_mast"}}, {{"z_m", 2.6}, {"on", "mast"}}}},
                         {"chains", {chain("stage_chain_L", 0.35), chain("stage_chain_R", -0.35)}}};
    return doc;
}

}  // namespace forkbench::testing_vehicles

// Every bundled input file validates against its JSON Schema (docs/schema/), and the schemas
// and the C++ readers reject the same counter-examples: a missing required field, a wrong
// type, a value out of range and an unknown key.
#include "bench/vehicle_file.h"
#include "bench/vehicle_spec.h"
#include "calibration/calibration_spec.h"
#include "common/errors.h"
#include "common/test_definition.h"
#include "tests/scratch_dir.h"
#include "tests/support/json_schema.h"
#include "tests/support/triplex_vehicle.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

using namespace forkbench;
using testing_schema::JsonSchema;
using testing_schema::readJson;
namespace fs = std::filesystem;

namespace {

const fs::path kData = FORKBENCH_DATA_DIR;
const fs::path kSchemas = kData / ".." / "docs" / "schema";

const JsonSchema& schema(const std::string& file) {
    static std::map<std::string, std::unique_ptr<JsonSchema>> cache;
    auto& s = cache[file];
    if (!s) s = std::make_unique<JsonSchema>(kSchemas, file);
    return *s;
}

/// The schema of a vehicle file's section: vehicle-<section, '_' as '-'>.schema.json.
std::string subsystemSchema(std::string section) {
    for (char& c : section)
        if (c == '_') c = '-';
    return "vehicle-" + section + ".schema.json";
}

/// A file beside a vehicle.json that no bundled vehicle names (an alternative section, such
/// as tyre-contacts-lugre.json): its section from its name.
std::string sectionOfFileName(const std::string& name) {
    for (const char* section : kSubsystemSections) {
        std::string prefix = section;
        for (char& c : prefix)
            if (c == '_') c = '-';
        if (name.rfind(prefix, 0) == 0) return section;
    }
    return "";
}

std::vector<fs::path> filesNamed(const fs::path& folder, const std::function<bool(const fs::path&)>& keep) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file() && keep(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// The reader's message for a document, "" when it reads.
std::string readerError(const std::function<void()>& read) {
    try {
        read();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

struct CounterExample {
    std::string what;                                    ///< for the failure message
    std::function<void(nlohmann::json&)> change;         ///< turns a good document bad
    std::vector<std::string> readerSays;                 ///< parts of the reader's message
};

/// Each counter-example is rejected by the schema and by the reader, the reader naming the
/// field; the unchanged document passes both.
void expectBothReject(const std::string& schemaFile, const nlohmann::json& good,
                      const std::function<void(const nlohmann::json&)>& read,
                      const std::vector<CounterExample>& examples) {
    ASSERT_EQ(schema(schemaFile).errors(good), "");
    ASSERT_EQ(readerError([&] { read(good); }), "");
    for (const CounterExample& e : examples) {
        nlohmann::json bad = good;
        e.change(bad);
        EXPECT_NE(schema(schemaFile).errors(bad), "") << schemaFile << " accepts " << e.what;
        const std::string message = readerError([&] { read(bad); });
        EXPECT_NE(message, "") << "the reader accepts " << e.what;
        for (const std::string& part : e.readerSays)
            EXPECT_NE(message.find(part), std::string::npos) << e.what << ": " << message;
    }
}

}  // namespace

TEST(InputSchemas, EveryBundledVehicleAndSubsystemFileValidates) {
    std::set<fs::path> covered;
    for (const fs::path& file : filesNamed(kData / "vehicles", [](const fs::path& p) { return p.filename() == "vehicle.json"; })) {
        const nlohmann::json doc = readJson(file);
        EXPECT_EQ(schema("vehicle.schema.json").errors(doc), "") << file;
        covered.insert(file);
        for (const char* section : kSubsystemSections) {
            if (!doc.contains(section) || !doc[section].is_string()) continue;
            const fs::path sub = file.parent_path() / doc[section].get<std::string>();
            EXPECT_EQ(schema(subsystemSchema(section)).errors(readJson(sub)), "") << sub;
            covered.insert(sub);
        }
    }
    for (const fs::path& file : filesNamed(kData / "vehicles", [](const fs::path& p) { return p.extension() == ".json"; })) {
        if (covered.count(file)) continue;
        const std::string section = sectionOfFileName(file.filename().string());
        ASSERT_NE(section, "") << file << ": no schema for this file: name it after its section or reference it";
        EXPECT_EQ(schema(subsystemSchema(section)).errors(readJson(file)), "") << file;
        covered.insert(file);
    }
    EXPECT_GE(covered.size(), 6u) << "two vehicles, two bodies files and the alternative tyre contacts";
}

TEST(InputSchemas, TheTriplexLiftDataValidateAndReadAndTheirTyposAreRejectedByBoth) {
    // No bundled truck has a triplex mast: the tests' variant of the Traigo 80 stands in.
    const fs::path entry = kData / "vehicles" / "traigo80" / "vehicle.json";
    const nlohmann::json good = testing_vehicles::triplexTraigoJson(entry.string());
    auto read = [&](const nlohmann::json& doc) { readVehicleSpecText(doc.dump(), entry.string()); };
    EXPECT_EQ(schema("vehicle.schema.json").errors(good), "");
    EXPECT_EQ(readerError([&] { read(good); }), "");
    expectBothReject("vehicle.schema.json", good, read,
                     {{"an unknown key in the middle stage",
                       [](nlohmann::json& d) { d["mast"]["lift"]["middle_stage"]["colour"] = "red"; },
                       {"mast.lift.middle_stage.colour", "unknown field"}},
                      {"a stage chain without its stage point",
                       [](nlohmann::json& d) { d["mast"]["lift"]["middle_stage"]["chains"][0].erase("stage_m"); },
                       {"stage_m", "missing"}}});
}

TEST(InputSchemas, EveryBundledTestDefinitionValidates) {
    const auto files = filesNamed(kData / "tests", [](const fs::path& p) { return p.filename() == "test.json"; });
    EXPECT_GE(files.size(), 5u);
    for (const fs::path& file : files) EXPECT_EQ(schema("test.schema.json").errors(readJson(file)), "") << file;
}

TEST(InputSchemas, EveryBundledCalibrationSpecValidates) {
    // The diagnosis' base parameters are calibration specs too (only "parameters" is read).
    std::vector<fs::path> files = filesNamed(kData / "calibration", [](const fs::path& p) { return p.extension() == ".json"; });
    for (const fs::path& f : filesNamed(kData / "diagnosis", [](const fs::path& p) { return p.extension() == ".json"; }))
        files.push_back(f);
    EXPECT_GE(files.size(), 4u);
    for (const fs::path& file : files) EXPECT_EQ(schema("calibration-spec.schema.json").errors(readJson(file)), "") << file;
}

TEST(InputSchemas, TestDefinitionCounterExamplesAreRejectedByBoth) {
    const nlohmann::json good = readJson(kData / "tests" / "traigo80-bump-11kmh" / "test.json");
    const std::string folder = "data/tests/traigo80-bump-11kmh";
    auto read = [&](const nlohmann::json& doc) { readTestDefinitionText(doc.dump(), folder); };
    expectBothReject("test.schema.json", good, read,
                     {{"a missing sample_rate_hz", [](nlohmann::json& d) { d.erase("sample_rate_hz"); },
                       {"test.json: sample_rate_hz", "missing"}},
                      {"speed_kmh as text", [](nlohmann::json& d) { d["speed_kmh"] = "11"; },
                       {"speed_kmh", "expected a number"}},
                      {"runs 0", [](nlohmann::json& d) { d["runs"] = 0; }, {"runs", "outside the expected range"}},
                      {"a negative obstacle height", [](nlohmann::json& d) { d["obstacle"]["height_m"] = -0.03; },
                       {"obstacle.height_m", "greater than zero"}},
                      {"a sensor name with a blank", [](nlohmann::json& d) { d["sensors"][0] = "F L"; },
                       {"sensors[0]", "letters and digits"}},
                      {"three rear hub sensors", [](nlohmann::json& d) { d["rear_sensors"] = {"RL", "RR", "CH"}; },
                       {"rear_sensors", "3 sensors"}},
                      {"a reference channel that is a force", [](nlohmann::json& d) { d["reference_channel"] = "FL_Fz"; },
                       {"reference_channel", "FL_Fz"}}});
    // Unknown keys are descriptive fields in a test.json: both accept them.
    nlohmann::json described = good;
    described["operator_note"] = "wet track";
    EXPECT_EQ(schema("test.schema.json").errors(described), "");
    EXPECT_EQ(readerError([&] { read(described); }), "");
}

TEST(InputSchemas, VehicleCounterExamplesAreRejectedByBoth) {
    const fs::path entry = kData / "vehicles" / "traigo80" / "vehicle.json";
    // Subsystem files inlined, mesh paths absolute: one document the reader takes as text.
    const nlohmann::json good = readVehicleJsonInlined(entry.string());
    auto read = [&](const nlohmann::json& doc) { readVehicleSpecText(doc.dump(), entry.string()); };
    expectBothReject(
        "vehicle.schema.json", good, read,
        {{"a missing name", [](nlohmann::json& d) { d.erase("name"); }, {"vehicle.json: name", "missing"}},
         {"gravity as text", [](nlohmann::json& d) { d["gravity_mps2"] = "9.81"; },
          {"gravity_mps2", "expected a number"}},
         {"a tyre radius of 5 m", [](nlohmann::json& d) { d["wheel_stations"][0]["tyres"][0]["radius_m"] = 5; },
          {"wheel_stations[0].tyres[0].radius_m", "outside the expected range"}},
         {"an unknown top-level key", [](nlohmann::json& d) { d["colour"] = "red"; }, {"colour", "unknown field"}},
         {"an unknown key in a body part", [](nlohmann::json& d) { d["bodies"][0]["parts"][0]["colour"] = "red"; },
          {"bodies[0].parts[0].colour", "unknown field"}},
         {"a pin without its axis",
          [](nlohmann::json& d) {
              for (auto& j : d["joints"])
                  if (j["type"] == "pin") {
                      j.erase("axis");
                      break;
                  }
          },
          {"axis", "missing"}}});
}

TEST(InputSchemas, SubsystemFileCounterExamplesAreRejectedByBoth) {
    // The Traigo 80 pointed at a tyre-contacts file of its own, in a scratch folder.
    const fs::path dir = testing_scratch::scratchDir("schema_subsystem");
    fs::remove_all(dir);
    fs::create_directories(dir);
    nlohmann::json vehicle = readVehicleJsonInlined((kData / "vehicles" / "traigo80" / "vehicle.json").string());
    const nlohmann::json contacts = vehicle["tyre_contacts"];
    vehicle["tyre_contacts"] = "contacts.json";
    std::ofstream(dir / "vehicle.json") << vehicle.dump(2);
    auto read = [&](const nlohmann::json& doc) {
        std::ofstream(dir / "contacts.json") << doc.dump(2);
        readVehicleSpec((dir / "vehicle.json").string());
    };
    expectBothReject("vehicle-tyre-contacts.schema.json", contacts, read,
                     {{"mu_static 5", [](nlohmann::json& d) { d["front"]["ground"]["mu_static"] = 5; },
                       {"contacts.json: tyre_contacts.front.ground.mu_static", "outside the expected range"}},
                      {"an unknown key", [](nlohmann::json& d) { d["rear"]["obstacle"]["grip"] = 1; },
                       {"contacts.json: tyre_contacts.rear.obstacle.grip", "unknown field"}},
                      {"a missing obstacle law", [](nlohmann::json& d) { d["front"].erase("obstacle"); },
                       {"tyre_contacts.front.obstacle", "missing"}}});
}

TEST(InputSchemas, CalibrationSpecCounterExamplesAreRejectedByBoth) {
    const fs::path file = kData / "calibration" / "record.json";
    const nlohmann::json good = readJson(file);
    auto read = [&](const nlohmann::json& doc) { readCalibrationSpecText(doc.dump(), "record.json"); };
    expectBothReject(
        "calibration-spec.schema.json", good, read,
        {{"missing parameters", [](nlohmann::json& d) { d.erase("parameters"); }, {"record.json: parameters", "missing"}},
         {"include_vehicle_unknowns as text", [](nlohmann::json& d) { d["include_vehicle_unknowns"] = "yes"; },
          {"include_vehicle_unknowns", "expected true or false"}},
         {"a tolerance of 0 %", [](nlohmann::json& d) { d["tolerances"] = {{"pk1_pct", 0}}; },
          {"tolerances.pk1_pct", "outside the expected range"}},
         {"an unknown key (a typo)", [](nlohmann::json& d) { d["optimizer"] = nlohmann::json::object(); },
          {"optimizer", "unknown field"}},
         {"both lower and lower_factor", [](nlohmann::json& d) { d["parameters"][0]["lower"] = 1; },
          {"parameters[0].lower", "not both"}},
         {"a source in a spec's parameter (a vehicle's unknowns may have one)",
          [](nlohmann::json& d) { d["parameters"][0]["source"] = "README.md"; }, {"parameters[0].source", "unknown field"}},
         {"an unknown parameter name", [](nlohmann::json& d) { d["parameters"][0]["name"] = "contact.front.ground.Q"; },
          {"parameters[0].name", "unknown parameter"}}});
}

TEST(InputSchemas, CampaignPlanSchemaTakesCasesOrADesign) {
    const JsonSchema& plan = schema("campaign-plan.schema.json");
    const nlohmann::json cases = nlohmann::json::parse(R"({"cases": [
        {"vehicle": "data/vehicles/traigo80/vehicle.json", "test": "data/tests/traigo80-bump-11kmh",
         "overrides": {"contact.front.ground.K": 2e8, "hub.rear.Ktz": 1e7}}]})");
    EXPECT_EQ(plan.errors(cases), "");
    const nlohmann::json design = nlohmann::json::parse(R"({"design": {"method": "lhs", "seed": 7, "samples": 20,
        "vehicle": "data/vehicles/traigo80/vehicle.json", "test": "data/tests/traigo80-bump-11kmh",
        "parameters": [{"name": "mass.chassis.counterweight.x", "lower": -1.8, "upper": -1.6}]}})");
    EXPECT_EQ(plan.errors(design), "");
    nlohmann::json both = cases;
    both["design"] = design["design"];
    EXPECT_NE(plan.errors(both), "") << "cases or a design, not both";
    nlohmann::json badMethod = design;
    badMethod["design"]["method"] = "random";
    EXPECT_NE(plan.errors(badMethod), "");
    nlohmann::json badName = cases;
    badName["cases"][0]["overrides"]["contact.front.ground.Q"] = 1;
    EXPECT_NE(plan.errors(badName), "");
    nlohmann::json testField = cases;
    testField["cases"][0]["overrides"]["speed_kmh"] = 8;
    testField["cases"][0]["sections"] = {{"tyre_contacts", "tyre-contacts-lugre.json"}};
    EXPECT_EQ(plan.errors(testField), "");
    nlohmann::json bodies = testField;
    bodies["cases"][0]["sections"] = {{"bodies", "other-bodies.json"}};
    EXPECT_NE(plan.errors(bodies), "") << "the bodies section is not replaceable";
}

TEST(InputSchemas, EveryBundledCampaignPlanValidates) {
    const auto files = filesNamed(kData / "campaigns", [](const fs::path& p) { return p.extension() == ".json"; });
    ASSERT_FALSE(files.empty());
    for (const fs::path& file : files) EXPECT_EQ(schema("campaign-plan.schema.json").errors(readJson(file)), "") << file;
}

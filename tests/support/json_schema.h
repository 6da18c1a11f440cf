#pragma once
/// The input files' JSON Schemas (docs/schema/) applied with valijson to nlohmann::json
/// documents, for the tests that hold the schemas and the readers to the same rules.
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace forkbench::testing_schema {

inline nlohmann::json readJson(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open");
    return nlohmann::json::parse(in);
}

/// One schema file of `folder`, its references to the other files of the folder resolved
/// ("calibration-spec.schema.json#/definitions/parameter_rules").
class JsonSchema {
public:
    JsonSchema(const std::filesystem::path& folder, const std::string& file) : name_(file) {
        const nlohmann::json root = readJson(folder / file);
        valijson::adapters::NlohmannJsonAdapter adapter(root);
        valijson::SchemaParser parser;  // draft-07
        auto fetch = [folder](const std::string& uri) -> const nlohmann::json* {
            const std::string document = uri.substr(0, uri.find('#'));
            return new nlohmann::json(readJson(folder / std::filesystem::path(document).filename()));
        };
        auto release = [](const nlohmann::json* document) { delete document; };
        parser.populateSchema(adapter, schema_, fetch, release);
    }

    /// Empty when `document` is valid, else the first errors, each with its path.
    std::string errors(const nlohmann::json& document) const {
        valijson::Validator validator;
        valijson::ValidationResults results;
        valijson::adapters::NlohmannJsonAdapter target(document);
        if (validator.validate(schema_, target, &results)) return "";
        std::string text;
        valijson::ValidationResults::Error error;
        for (int n = 0; n < 40 && results.popError(error); ++n) {
            std::string where;
            for (const auto& part : error.context) where += part;
            text += name_ + ": " + where + ": " + error.description + "\n";
        }
        return text.empty() ? name_ + ": invalid" : text;
    }

private:
    std::string name_;
    valijson::Schema schema_;
};

}  // namespace forkbench::testing_schema

#pragma once
/// Strict reading of JSON input files with messages that name the file and the field.
///
/// A JsonObject wraps one JSON object of a file together with its path inside the file
/// ("bodies[2].mass_kg"). Every getter validates type and range and throws InputError
/// quoting file, field, value and expectation. In files users write by hand, unknown
/// keys are typos: call `rejectUnknownKeys()` once all known keys were read.
#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace forkbench {

/// Parse a JSON file; throws InputError naming the file on I/O or syntax errors.
nlohmann::json readJsonFile(const std::string& path);
/// Parse JSON text read from `file` (named in the message of a syntax error).
nlohmann::json parseJsonText(const std::string& text, const std::string& file);

class JsonObject {
public:
    /// @throws InputError if `value` is not an object.
    JsonObject(const nlohmann::json& value, std::string file, std::string path);

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    /// "file: field" for messages about this object or one of its keys.
    std::string where(const std::string& key = "") const;

    bool has(const std::string& key) const;

    /// A finite number within [lower, upper] (inclusive by default).
    double getNumber(const std::string& key, double lower = -1e300, double upper = 1e300) const;
    double getNumber(const std::string& key, double defaultValue, double lower, double upper) const;
    /// A strictly positive finite number.
    double getPositive(const std::string& key) const;
    double getPositive(const std::string& key, double defaultValue) const;
    int getInteger(const std::string& key, int lower, int upper) const;
    bool getBool(const std::string& key) const;
    bool getBool(const std::string& key, bool defaultValue) const;
    std::string getString(const std::string& key) const;
    std::string getString(const std::string& key, const std::string& defaultValue) const;
    /// One of the allowed strings.
    std::string getChoice(const std::string& key, const std::vector<std::string>& allowed) const;
    std::string getChoice(const std::string& key, const std::vector<std::string>& allowed,
                          const std::string& defaultValue) const;
    std::array<double, 3> getVec3(const std::string& key) const;
    std::array<double, 3> getVec3(const std::string& key, const std::array<double, 3>& defaultValue) const;
    std::vector<double> getNumberArray(const std::string& key) const;
    std::vector<std::string> getStringArray(const std::string& key) const;

    JsonObject getObject(const std::string& key) const;
    std::optional<JsonObject> findObject(const std::string& key) const;
    /// The elements of an array of objects; an absent key gives an empty list only if
    /// `required` is false.
    std::vector<JsonObject> getObjectArray(const std::string& key, bool required = true) const;

    /// Marks a key as known without reading it (descriptive fields such as "source").
    void allow(const std::string& key) const { used_.insert(key); }
    /// @throws InputError for the first key that no getter asked for.
    void rejectUnknownKeys() const;

    const nlohmann::json& raw() const { return value_; }

private:
    const nlohmann::json& require(const std::string& key) const;

    const nlohmann::json& value_;
    std::string file_;
    std::string path_;
    mutable std::set<std::string> used_;
};

}  // namespace forkbench

#include "common/json_input.h"

#include "common/errors.h"
#include "common/message_text.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace forkbench {

namespace {
/// A JSON value as the message quotes it: its JSON text, clipped (message_text.h).
std::string describe(const nlohmann::json& value) {
    // The replacement handler: a message must not throw on a string of invalid UTF-8.
    return clipForMessage(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}
}  // namespace

nlohmann::json readJsonFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseJsonText(text.str(), path);
}

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(file + ": not valid JSON (" + e.what() + ")");
    } catch (const nlohmann::json::out_of_range& e) {
        // A number beyond the range of a double (1e999): the parser has no NaN or inf.
        throw InputError(file + ": a number is out of range (" + e.what() + "), expected a finite double");
    }
}

JsonObject::JsonObject(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {
    if (!value_.is_object())
        throw InputError(where() + ": expected a JSON object, got " + describe(value_));
}

std::string JsonObject::where(const std::string& key) const {
    std::string field = path_;
    if (!key.empty()) field = field.empty() ? key : field + "." + key;
    return field.empty() ? file_ : file_ + ": " + field;
}

bool JsonObject::has(const std::string& key) const {
    used_.insert(key);
    return value_.contains(key);
}

const nlohmann::json& JsonObject::require(const std::string& key) const {
    used_.insert(key);
    auto it = value_.find(key);
    if (it == value_.end()) throw InputError(where(key) + ": required field is missing");
    return *it;
}

double JsonObject::getNumber(const std::string& key, double lower, double upper) const {
    const nlohmann::json& v = require(key);
    if (!v.is_number())
        throw InputError(where(key) + ": expected a number, got " + describe(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw InputError(where(key) + ": value is not finite");
    if (x < lower || x > upper) {
        std::ostringstream msg;
        msg << where(key) << ": value " << x << " is outside the expected range [" << lower << ", "
            << upper << "]";
        throw InputError(msg.str());
    }
    return x;
}

double JsonObject::getNumber(const std::string& key, double defaultValue, double lower,
                             double upper) const {
    return has(key) ? getNumber(key, lower, upper) : defaultValue;
}

double JsonObject::getPositive(const std::string& key) const {
    const double x = getNumber(key);
    if (!(x > 0)) {
        std::ostringstream msg;
        msg << where(key) << ": value " << x << " must be greater than zero";
        throw InputError(msg.str());
    }
    return x;
}

double JsonObject::getPositive(const std::string& key, double defaultValue) const {
    return has(key) ? getPositive(key) : defaultValue;
}

int JsonObject::getInteger(const std::string& key, int lower, int upper) const {
    const nlohmann::json& v = require(key);
    if (!v.is_number_integer())
        throw InputError(where(key) + ": expected an integer, got " + describe(v));
    const long long x = v.get<long long>();
    if (x < lower || x > upper) {
        std::ostringstream msg;
        msg << where(key) << ": value " << x << " is outside the expected range [" << lower << ", "
            << upper << "]";
        throw InputError(msg.str());
    }
    return static_cast<int>(x);
}

bool JsonObject::getBool(const std::string& key) const {
    const nlohmann::json& v = require(key);
    if (!v.is_boolean()) throw InputError(where(key) + ": expected true or false, got " + describe(v));
    return v.get<bool>();
}

bool JsonObject::getBool(const std::string& key, bool defaultValue) const {
    return has(key) ? getBool(key) : defaultValue;
}

std::string JsonObject::getString(const std::string& key) const {
    const nlohmann::json& v = require(key);
    if (!v.is_string()) throw InputError(where(key) + ": expected a string, got " + describe(v));
    return v.get<std::string>();
}

std::string JsonObject::getString(const std::string& key, const std::string& defaultValue) const {
    return has(key) ? getString(key) : defaultValue;
}

std::string JsonObject::getChoice(const std::string& key,
                                  const std::vector<std::string>& allowed) const {
    const std::string s = getString(key);
    for (const auto& a : allowed)
        if (s == a) return s;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(where(key) + ": value " + quoteForMessage(s) + " is not one of: " + list);
}

std::string JsonObject::getChoice(const std::string& key, const std::vector<std::string>& allowed,
                                  const std::string& defaultValue) const {
    return has(key) ? getChoice(key, allowed) : defaultValue;
}

std::vector<double> JsonObject::getNumberArray(const std::string& key) const {
    const nlohmann::json& v = require(key);
    if (!v.is_array()) throw InputError(where(key) + ": expected an array of numbers, got " + describe(v));
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
            throw InputError(where(key) + "[" + std::to_string(i) + "]: expected a finite number, got " +
                             describe(v[i]));
        out.push_back(v[i].get<double>());
    }
    return out;
}

std::array<double, 3> JsonObject::getVec3(const std::string& key) const {
    const std::vector<double> a = getNumberArray(key);
    if (a.size() != 3)
        throw InputError(where(key) + ": expected 3 numbers [x, y, z], got " + std::to_string(a.size()));
    return {a[0], a[1], a[2]};
}

std::array<double, 3> JsonObject::getVec3(const std::string& key,
                                          const std::array<double, 3>& defaultValue) const {
    return has(key) ? getVec3(key) : defaultValue;
}

std::vector<std::string> JsonObject::getStringArray(const std::string& key) const {
    const nlohmann::json& v = require(key);
    if (!v.is_array()) throw InputError(where(key) + ": expected an array of strings, got " + describe(v));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string())
            throw InputError(where(key) + "[" + std::to_string(i) + "]: expected a string, got " +
                             describe(v[i]));
        out.push_back(v[i].get<std::string>());
    }
    return out;
}

JsonObject JsonObject::getObject(const std::string& key) const {
    return JsonObject(require(key), file_, path_.empty() ? key : path_ + "." + key);
}

std::optional<JsonObject> JsonObject::findObject(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return getObject(key);
}

std::vector<JsonObject> JsonObject::getObjectArray(const std::string& key, bool required) const {
    std::vector<JsonObject> out;
    if (!required && !has(key)) return out;
    const nlohmann::json& v = require(key);
    if (!v.is_array()) throw InputError(where(key) + ": expected an array of objects, got " + describe(v));
    const std::string base = path_.empty() ? key : path_ + "." + key;
    for (std::size_t i = 0; i < v.size(); ++i)
        out.emplace_back(v[i], file_, base + "[" + std::to_string(i) + "]");
    return out;
}

void JsonObject::rejectUnknownKeys() const {
    for (auto it = value_.begin(); it != value_.end(); ++it)
        if (!used_.count(it.key()))
            throw InputError(where(clipForMessage(it.key())) + ": unknown field (a typo?)");
}

}  // namespace forkbench

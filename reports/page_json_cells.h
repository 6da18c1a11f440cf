#pragma once
/// Table cells from the open JSON of calibration.json and diagnosis.json, shared by the
/// calibration pages (page_calibration.cpp, page_calibration_parameters.cpp) and the diagnosis
/// page (page_diagnosis.cpp).
#include "reports/pdf_plot.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace forkbench::report {

/// `j[key]` when it is an object, else an empty object: optional sections and their parts.
inline const nlohmann::json& jsonMember(const nlohmann::json& j, const char* key) {
    static const nlohmann::json empty = nlohmann::json::object();
    return j.is_object() && j.contains(key) && j[key].is_object() ? j[key] : empty;
}

/// `j[key]` if it is a number, else NaN (shown as "-").
inline double jsonNumber(const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

/// `j[key]` as text: strings as they are, booleans as yes/no, numbers with 4 significant
/// digits; `fallback` when absent or of another type.
inline std::string jsonText(const nlohmann::json& j, const char* key, const std::string& fallback = "-") {
    if (!j.is_object() || !j.contains(key)) return fallback;
    const nlohmann::json& v = j[key];
    if (v.is_string()) return v.get<std::string>();
    if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
    if (v.is_number()) return plot::formatSignificant(v.get<double>(), 4);
    return fallback;
}

/// At most `maxRows` rows: the rest are summarised in a last row ("+N more in <file>").
template <class Row>
void capRows(std::vector<Row>& rows, std::size_t maxRows, const std::string& file) {
    if (rows.size() <= maxRows) return;
    const std::size_t hidden = rows.size() - (maxRows - 1);
    rows.resize(maxRows - 1);
    rows.push_back({{"+" + std::to_string(hidden) + " more in " + file, plot::Colour::White, plot::Font::SansItalic}});
}

}  // namespace forkbench::report

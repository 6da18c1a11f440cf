#include "reports/load_case_pages.h"

#include "reports/report_pages.h"

#include "common/name_suffix.h"

#include <cmath>
#include <filesystem>

namespace forkbench::report {

using namespace plot;
using json = nlohmann::json;

namespace {

/// A summary.json key's unit from its documented suffix, with the scale the table prints it in.
struct KeyUnit {
    const char* suffix;
    const char* unit;
    double scale;
    int decimals;
};
constexpr KeyUnit kKeyUnits[] = {{"_N", "kN", 1e-3, 2},  {"_Pa", "MPa", 1e-6, 3}, {"_mps2", "m/s²", 1, 3},
                                 {"_mps", "m/s", 1, 3},  {"_hz", "Hz", 1, 3},     {"_J", "J", 1, 1},
                                 {"_m", "m", 1, 3},      {"_s", "s", 1, 3},       {"_kg", "kg", 1, 0}};

std::string formatValue(const json& v, const KeyUnit* unit) {
    if (v.is_number()) {
        const double x = v.get<double>();
        return unit ? formatFixed(x * unit->scale, unit->decimals) : formatSignificant(x, 4);
    }
    if (v.is_null()) return "-";
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

/// One row per key of a summary block: the name without its unit suffix, the value(s) in the unit.
std::vector<std::vector<Cell>> keyFigureRows(const json& block) {
    std::vector<std::vector<Cell>> rows;
    for (const auto& [key, value] : block.items()) {
        const KeyUnit* unit = nullptr;
        for (const KeyUnit& u : kKeyUnits)
            if (hasNameSuffix(key, u.suffix)) {
                unit = &u;
                break;
            }
        const std::string name = unit ? key.substr(0, key.size() - std::string(unit->suffix).size()) : key;
        std::string text;
        if (value.is_object()) {
            for (const auto& [part, v] : value.items()) text += (text.empty() ? "" : ",  ") + part + " " + formatValue(v, unit);
        } else {
            text = formatValue(value, unit);
        }
        rows.push_back({{name}, {text}, {unit ? unit->unit : ""}});
    }
    return rows;
}

}  // namespace

std::string LoadCaseContext::footerLine() const {
    const json& s = inputs.run.summary;
    return s["vehicle"].get<std::string>() + " on " + s["test"].get<std::string>() + " (" + inputs.kind + ")  |  " +
           generator;
}

void drawLoadCaseTitlePage(PdfDocument& doc, const LoadCaseContext& c) {
    const LoadCaseInputs& in = c.inputs;
    const json& s = in.run.summary;
    const double L = PageLayout::left, R = PageLayout::right, top = doc.height_mm();
    doc.text(L, top - 18, "forkbench load-case report", TextSize::title, 0.0, Font::SansBold);
    doc.text(L, top - 27, s["vehicle"].get<std::string>() + ": " + s["test"].get<std::string>() + " (" + in.kind + ")",
             1.3 * TextSize::heading, 0.0, Font::Sans, Colour::DarkGrey);

    // The run in one sentence; a failed check colours it, as the run report's verdict.
    const bool allPass = allChecksPass(c.checks);
    const double boxTop = top - 34;
    const auto lines = PdfDocument::wrapText(R - L - 6, c.summary, TextSize::heading, Font::SansBold).size();
    const Box box{L, boxTop - 6.0 - PdfDocument::kLineSpacing * TextSize::heading * static_cast<double>(lines), R, boxTop};
    doc.fill(box, allPass ? Colour::NoteFill : Colour::FailFill);
    doc.stroke(box, {allPass ? Colour::Grey : Colour::Red, 0.5, 1});
    doc.paragraph(L + 3, boxTop - 3.5, R - L - 6, c.summary, TextSize::heading, Font::SansBold);

    const double rowH = 4.0, textH = TextSize::table;
    std::vector<std::vector<Cell>> run{
        {{"vehicle"}, {s["vehicle"].get<std::string>()}},
        {{"test"}, {s["test"].get<std::string>() + ", kind " + in.kind}},
        {{"simulated"}, {formatFixed(findSummaryNumber(s, {"sim_time_s"}), 3) + " s, the record from " +
                         formatFixed(findSummaryNumber(s, {"record_start_sim_s"}), 3) + " s simulated time; " +
                         std::to_string(in.run.loads->sampleCount()) + " samples in loads.csv"}},
        {{"folder"}, {std::filesystem::path(in.folder).lexically_normal().string()}},
        {{"report made"}, {c.generatedUtc + " by " + c.generator}},
    };
    double y = doc.table(L, box.bottom - 5, {{"run", 28, 0}, {"", R - L - 28, 0}}, run, rowH, textH);

    // Physics checks.
    std::vector<std::vector<Cell>> checks;
    for (const auto& check : c.checks)
        checks.push_back({{check.what}, {check.measured}, {check.expected},
                          {check.pass ? "pass" : "fail", check.pass ? Colour::PassFill : Colour::FailFill, Font::SansBold}});
    doc.text(L, y - 5, "Checks against physics and the design", TextSize::heading, 0.0, Font::SansBold);
    y = doc.table(L, y - 8, {{"check", 78, 0}, {"this run", 46, 1}, {"expected", 44, 1}, {"", 12, 0.5}}, checks, rowH,
                  TextSize::small);

    // The kind's own figures, as summary.json has them.
    const char* block = in.kind == "braking" ? "braking" : in.kind == "lift_cycle" ? "lift" : "features";
    if (s.contains(block) && s[block].is_object()) {
        doc.text(L, y - 5, std::string("Key figures (summary.json: ") + block + ")", TextSize::heading, 0.0,
                 Font::SansBold);
        y = doc.table(L, y - 8, {{"figure", 52, 0}, {"value", R - L - 70, 0}, {"unit", 18, 0}}, keyFigureRows(s[block]),
                      3.6, TextSize::small);
    }

    std::vector<std::vector<Cell>> statics;
    for (const std::string& station : in.names.stations)
        statics.push_back({{station},
                           {formatFixed(findSummaryNumber(s, {"static_hub_force_N", station}) / 1000, 2) + " kN"},
                           {formatFixed(findSummaryNumber(s, {"static_tyre_load_N", station}) / 1000, 2) + " kN"}});
    doc.text(L, y - 5, "Static loads (at rest, with the payload)", TextSize::heading, 0.0, Font::SansBold);
    doc.table(L, y - 8, {{"station", 26, 0}, {"hub |F|", 26, 1}, {"tyre load", 40, 1}}, statics, rowH, textH);

    // The labelled linearised modes of a bump run (summary.json's modes), beside the statics.
    std::vector<std::vector<Cell>> modes;
    if (const auto it = s.find("modes"); it != s.end() && it->is_array())
        for (const auto& m : *it)
            if (m.is_object() && m.value("label", "other") != "other")
                modes.push_back({{m.value("label", "")},
                                 {formatFixed(findSummaryNumber(m, {"frequency_hz"}), 3) + " Hz"},
                                 {formatFixed(100 * findSummaryNumber(m, {"damping_ratio"}), 1) + " %"}});
    if (!modes.empty()) {
        doc.text(L + 100, y - 5, "Linearised modes (labelled)", TextSize::heading, 0.0, Font::SansBold);
        doc.table(L + 100, y - 8, {{"mode", 30, 0}, {"frequency", 26, 1}, {"damping", 24, 1}}, modes, rowH, textH);
    }

    doc.line(L, 17.5, R, 17.5, {Colour::Grey, 0.4, 1});
    doc.text(L, 14.5, "Data: summary.json, loads.csv" + std::string(in.motion ? ", motion.csv" : ""), TextSize::small,
             0.0, Font::Sans, Colour::DarkGrey);
    doc.text(L, 10.5, c.footerLine(), TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
    doc.text(R, 10.5, "page 1 / " + std::to_string(c.pageCount), TextSize::body, 1.0, Font::Sans, Colour::DarkGrey);
}

}  // namespace forkbench::report

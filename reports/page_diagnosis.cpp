// The diagnosis page: diagnose/diagnosis.json, top to bottom the verdict box, the symptoms,
// the ranked candidates, the base against the extended model beside the extension's
// parameters, and the held-out residual of every model as bars.
#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

/// A target or residual value of diagnosis.json's open `targets` objects, in a few characters.
std::string describeValue(const json& v) {
    if (v.is_number()) return formatSignificant(v.get<double>(), 4);
    if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
    if (v.is_string()) return v.get<std::string>();
    if (v.is_object()) {
        // {"model": 20.47, "error_pct": 3.07} -> "20.47 (+3.07 %)"
        std::string value, error;
        for (const char* key : {"model", "calibrated", "value", "simulated"})
            if (value.empty() && v.contains(key) && v[key].is_number()) value = formatSignificant(v[key].get<double>(), 4);
        if (v.contains("error_pct") && v["error_pct"].is_number()) error = formatPercent(v["error_pct"].get<double>(), 2);
        if (!value.empty() || !error.empty())
            return value.empty() ? error : error.empty() ? value : value + " (" + error + ")";
    }
    std::string dump = v.dump();
    return dump.size() > 40 ? dump.substr(0, 37) + "..." : dump;
}

/// "m/s^2" as "m/s²".
std::string prettyUnit(std::string unit) {
    for (std::size_t at; (at = unit.find("^2")) != std::string::npos;) unit.replace(at, 2, "²");
    return unit;
}

/// The shaded box with the named cause and its evidence under the page caption. Returns the
/// top for the symptom table.
double drawVerdictBox(PdfDocument& doc, const json& verdict, const std::string& cause, double top) {
    std::string evidence;
    if (verdict.contains("evidence") && verdict["evidence"].is_array())
        for (const auto& e : verdict["evidence"])
            if (e.is_string()) evidence += (evidence.empty() ? "" : "; ") + e.get<std::string>();
    const std::string headline = cause == "none" ? "Named cause: none (no extension earns its parameters on held-out data)"
                                                 : "Named cause: " + cause;
    const auto lines = PdfDocument::wrapText(PageLayout::right - PageLayout::left - 6, "Evidence: " + evidence, TextSize::body);
    const double boxHeight = 9 + PdfDocument::kLineSpacing * 2.6 * static_cast<double>(evidence.empty() ? 0 : lines.size());
    const Box vbox{PageLayout::left, top - 2 - boxHeight, PageLayout::right, top - 2};
    doc.fill(vbox, Colour::NoteFill);
    doc.stroke(vbox, {Colour::Grey, 0.5, 1});
    doc.text(PageLayout::left + 3, vbox.top - 4, headline, TextSize::heading, 0.0, Font::SansBold);
    if (!evidence.empty())
        doc.paragraph(PageLayout::left + 3, vbox.top - 8, PageLayout::right - PageLayout::left - 6, "Evidence: " + evidence,
                      TextSize::body);
    return vbox.bottom - 7;
}

/// The symptoms, one row per kind: on how many channels, and the largest on which (the full
/// list is in diagnosis.json). Returns the table's bottom.
double drawSymptomTable(PdfDocument& doc, const json& d, double y) {
    struct SymptomKind {
        std::string name, unit, channel;
        double largest = NAN;
        std::vector<std::string> channels;
    };
    std::vector<SymptomKind> kinds;
    if (d.contains("symptoms") && d["symptoms"].is_array())
        for (const auto& s : d["symptoms"]) {
            const std::string name = jsonText(s, "name");
            auto it = std::find_if(kinds.begin(), kinds.end(), [&](const SymptomKind& k) { return k.name == name; });
            if (it == kinds.end()) it = kinds.insert(kinds.end(), {name, prettyUnit(jsonText(s, "unit", "")), "", NAN, {}});
            it->channels.push_back(jsonText(s, "channel", ""));
            const double v = jsonNumber(s, "value");
            if (std::isfinite(v) && !(std::abs(v) <= std::abs(it->largest))) {
                it->largest = v;
                it->channel = jsonText(s, "channel", "");
            }
        }
    std::vector<std::vector<Cell>> symptoms;
    for (const auto& k : kinds)
        symptoms.push_back({{k.name},
                            {k.channels.size() == 1 ? k.channels.front() : std::to_string(k.channels.size()) + " channels"},
                            {formatSignificant(k.largest, 4) + " " + k.unit},
                            {k.channel}});
    capRows(symptoms, 12, "diagnosis.json");
    doc.text(PageLayout::left, y, "Symptoms (largest value of each kind; every channel in diagnosis.json)", TextSize::heading,
             0.0, Font::SansBold);
    return doc.table(PageLayout::left, y - 3, {{"symptom", 80, 0}, {"found on", 34, 0}, {"largest", 40, 1}, {"on", 26, 0}},
                     symptoms.empty() ? std::vector<std::vector<Cell>>{{{"none listed"}}} : symptoms, 3.8,
                     TextSize::table);
}

/// diagnosis.json's candidates by their criterion, lowest (best) first; those without one last.
std::vector<json> rankCandidates(const json& d) {
    std::vector<json> candidates;
    if (d.contains("candidates") && d["candidates"].is_array())
        for (const auto& cand : d["candidates"]) candidates.push_back(cand);
    std::stable_sort(candidates.begin(), candidates.end(), [](const json& a, const json& b) {
        const double ca = jsonNumber(a, "criterion"), cb = jsonNumber(b, "criterion");
        return (std::isfinite(ca) ? ca : INFINITY) < (std::isfinite(cb) ? cb : INFINITY);
    });
    return candidates;
}

/// The ranked candidates, the named cause in green, each with its held-out gain as a bar
/// about a zero line. Returns the table's bottom.
double drawCandidateRanking(PdfDocument& doc, const std::vector<json>& candidates, const std::string& cause, double y) {
    double maxGain = 1;
    for (const auto& cand : candidates) maxGain = std::max(maxGain, std::abs(jsonNumber(cand, "heldout_residual_gain_pct")));
    std::vector<std::vector<Cell>> ranked;
    int rank = 0;
    for (const auto& cand : candidates) {
        const bool named = jsonText(cand, "id") == cause;
        const Colour fill = named ? Colour::PassFill : Colour::White;
        ranked.push_back({{std::to_string(++rank), fill},
                          {jsonText(cand, "id"), fill, named ? Font::SansBold : Font::Sans},
                          {formatPercent(jsonNumber(cand, "heldout_residual_gain_pct"), 1), fill},
                          {jsonText(cand, "criterion_name"), fill},
                          {formatSignificant(jsonNumber(cand, "criterion"), 4), fill},
                          {"", fill}});
    }
    capRows(ranked, 10, "diagnosis.json");
    const double rankTop = y - 7;
    doc.text(PageLayout::left, rankTop, "Candidates, ranked (green: the named cause)", TextSize::heading, 0.0, Font::SansBold);
    const double barLeft = PageLayout::left + 137, barRight = PageLayout::right - 2, rowHeight = 3.9;
    const double bottom =
        doc.table(PageLayout::left, rankTop - 3,
                  {{"", 8, 1}, {"extension", 40, 0}, {"held-out gain", 28, 1}, {"criterion", 32, 0}, {"value", 24, 1},
                   {"gain", barRight - barLeft + 3, 0}},
                  ranked.empty() ? std::vector<std::vector<Cell>>{{{""}, {"none listed"}}} : ranked, rowHeight, TextSize::table);
    const double zeroX = barLeft + 0.5 * (barRight - barLeft);
    for (std::size_t k = 0; k < candidates.size() && k < ranked.size(); ++k) {
        const double gain = jsonNumber(candidates[k], "heldout_residual_gain_pct");
        if (!std::isfinite(gain)) continue;
        const double yc = rankTop - 3 - rowHeight * (static_cast<double>(k) + 1.5);
        const double x1 = zeroX + 0.5 * (barRight - barLeft) * gain / maxGain;
        doc.fill({std::min(zeroX, x1), yc - 1.1, std::max(zeroX, x1), yc + 1.1}, gain >= 0 ? Colour::Green : Colour::Red);
        doc.line(zeroX, yc - 1.6, zeroX, yc + 1.6, {Colour::DarkGrey, 0.4, 1});
    }
    return bottom;
}

/// The held-out residual RMS and the base model's targets, base against extended, at the
/// left under `top`. Returns the table's bottom.
double drawBaseAgainstExtendedTable(PdfDocument& doc, const json& baseline, const json& extended, double top) {
    std::vector<std::vector<Cell>> before{{{"held-out residual RMS [m/s²]"},
                                           {formatFixed(jsonNumber(baseline, "heldout_residual_rms_mps2"), 3)},
                                           {formatFixed(jsonNumber(extended, "heldout_residual_rms_mps2"), 3),
                                            Colour::White, Font::SansBold}}};
    const json baseTargets = baseline.value("targets", json::object());
    const json extTargets = extended.value("targets", json::object());
    for (const auto& [name, value] : baseTargets.items())
        before.push_back({{name}, {describeValue(value)},
                          {extTargets.contains(name) ? describeValue(extTargets[name]) : "-"}});
    capRows(before, 7, "diagnosis.json");
    doc.text(PageLayout::left, top, "Base model against the extended model", TextSize::heading, 0.0, Font::SansBold);
    return doc.table(PageLayout::left, top - 3, {{"", 48, 0}, {"base", 32, 1}, {"extended", 32, 1}}, before, 3.8,
                     TextSize::table);
}

/// The extended model's fitted parameters (those of the named candidate when diagnosis.json's
/// extended model lists none), at the right under `top`. Returns the table's bottom.
double drawExtendedParameterTable(PdfDocument& doc, const json& extended, const std::vector<json>& candidates,
                                  const std::string& cause, double top) {
    std::vector<std::vector<Cell>> params;
    json fitted = extended.value("parameters", json::object());
    for (const auto& cand : candidates)
        if (fitted.empty() && jsonText(cand, "id") == cause) fitted = cand.value("parameters", json::object());
    if (fitted.is_object())
        for (const auto& [name, value] : fitted.items()) params.push_back({{name}, {describeValue(value)}});
    capRows(params, 9, "diagnosis.json");
    const double paramsLeft = PageLayout::left + 118;
    doc.text(paramsLeft, top, "Extended model (" + cause + ")", TextSize::heading, 0.0, Font::SansBold);
    return doc.table(paramsLeft, top - 3, {{"parameter", 44, 0}, {"value", 18, 1}},
                     params.empty() ? std::vector<std::vector<Cell>>{{{"no extension named"}}} : params, 3.8,
                     TextSize::table);
}

/// Bars of the held-out residual RMS of the base model and of the first ranked candidates,
/// rms_base (1 - gain / 100), the named cause in green; nothing when there is no base value,
/// no candidate or no room under `chartTop`.
void drawHeldoutResidualChart(PdfDocument& doc, double base, const std::vector<json>& candidates,
                              const std::string& cause, double chartTop) {
    const Box chart{PageLayout::plotLeft, std::max(PageLayout::contentBottom + 18, chartTop - 70), PageLayout::plotRight,
                    chartTop};
    if (!std::isfinite(base) || candidates.empty() || chart.height() < 30) return;
    std::vector<double> rms{base};
    std::vector<std::string> names{"base"};
    for (const auto& cand : candidates) {
        const double gain = jsonNumber(cand, "heldout_residual_gain_pct");
        rms.push_back(std::isfinite(gain) ? base * (1.0 - gain / 100.0) : NAN);
        names.push_back(jsonText(cand, "id"));
    }
    const std::size_t n = std::min<std::size_t>(rms.size(), 11);
    double highest = 0;
    for (std::size_t k = 0; k < n; ++k)
        if (std::isfinite(rms[k])) highest = std::max(highest, rms[k]);
    Axes axes(doc, chart, {0.0, static_cast<double>(n), "", false, false},
              {0.0, 1.15 * highest, "held-out residual RMS [m/s²]"});
    axes.drawFrame("held-out residual: base model and each candidate (ranked)");
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(rms[k])) continue;
        const Colour fill = k == 0 ? Colour::Grey : names[k] == cause ? Colour::Green : Colour::Blue;
        axes.bars({k + 0.2, k + 0.8}, {rms[k]}, fill, {Colour::DarkGrey, 0.4, 1});
        axes.text(k + 0.5, rms[k] + 0.03 * highest, formatFixed(rms[k], 3), TextSize::small, 0.5);
        // Names alternate between two lines so that long ones do not run into each other.
        doc.text(chart.left + (static_cast<double>(k) + 0.5) / static_cast<double>(n) * chart.width(),
                 chart.bottom - (k % 2 == 0 ? 3.5 : 7.0), names[k], TextSize::small, 0.5,
                 names[k] == cause ? Font::SansBold : Font::Sans);
    }
}

}  // namespace

void drawDiagnosisPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    const double top = drawPageFrame(
        doc, c, "Diagnosis: symptoms, candidates, named cause",
        "What the calibrated model gets wrong (symptoms with numbers), each candidate model extension fitted and "
        "scored on data held out from its fit (gain = reduction of the held-out residual RMS; ranked by the "
        "criterion, lower is better, penalising added parameters), and the verdict: the extension that earns its "
        "parameters, or none.",
        {"diagnose/diagnosis.json", "diagnose/vehicle.extended.json", "diagnose/candidates/"});
    if (!in.diagnosis) {
        drawNotRun(doc, {PageLayout::left, top - 70, PageLayout::right, top - 10}, "Diagnosis", in.diagnosisAbsence);
        return;
    }
    const json& d = *in.diagnosis;
    const json verdict = d.value("verdict", json::object());
    const std::string cause = jsonText(verdict, "cause", "none");
    const double symptomsTop = drawVerdictBox(doc, verdict, cause, top);
    const double symptomsEnd = drawSymptomTable(doc, d, symptomsTop);
    const std::vector<json> candidates = rankCandidates(d);
    const double rankingEnd = drawCandidateRanking(doc, candidates, cause, symptomsEnd);

    const json baseline = d.value("baseline", json::object()), extended = d.value("extended", json::object());
    const double lowTop = rankingEnd - 7;
    const double comparisonEnd = drawBaseAgainstExtendedTable(doc, baseline, extended, lowTop);
    const double parametersEnd = drawExtendedParameterTable(doc, extended, candidates, cause, lowTop);
    drawHeldoutResidualChart(doc, jsonNumber(baseline, "heldout_residual_rms_mps2"), candidates, cause,
                             std::min(comparisonEnd, parametersEnd) - 14);
}

}  // namespace forkbench::report

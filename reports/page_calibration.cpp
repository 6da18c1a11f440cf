// The first model-updating page: calibrate/calibration.json, top to bottom the headline, the
// verdict on held-out data with the failed targets, the warnings, the targets (pk1, pk2, both
// body lines and their order), the records before and after per channel and half (their table in
// page_calibration_records.cpp), and the FL hub's vertical force before and after. The parameters
// and the objective history follow on the next page (page_calibration_parameters.cpp).
#include "reports/page_calibration_records.h"
#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

/// "algorithm lm, objective record, 42 evaluations, converged, result feasible", red when not.
void drawCalibrationHeadline(PdfDocument& doc, const json& cal, double top) {
    const bool feasible = cal.contains("feasible") && cal["feasible"].is_boolean() && cal["feasible"].get<bool>();
    std::string converged;
    if (cal.contains("converged") && cal["converged"].is_boolean())
        converged = cal["converged"].get<bool>() ? ", converged" : ", NOT converged";
    doc.text(PageLayout::left, top - 4,
             "algorithm " + jsonText(cal, "algorithm") + ", objective " + jsonText(cal, "objective") + ", " +
                 jsonText(cal, "evaluations") + " evaluations" + converged + ", result " +
                 (feasible ? "feasible" : "NOT feasible"),
             TextSize::heading, 0.0, Font::SansBold, feasible ? Colour::Black : Colour::Red);
}

/// The targets the calibrated model misses: calibration.json's "targets_failed" when it has
/// one, else those whose "pass" is false (the published layout has no list).
std::vector<std::string> listFailedTargets(const json& cal) {
    std::vector<std::string> out;
    if (cal.contains("targets_failed") && cal["targets_failed"].is_array()) {
        for (const auto& t : cal["targets_failed"])
            if (t.is_string()) out.push_back(t.get<std::string>());
        return out;
    }
    for (const auto& [name, t] : jsonMember(cal, "targets").items())
        if (t.is_object() && t.contains("pass") && t["pass"].is_boolean() && !t["pass"].get<bool>()) out.push_back(name);
    return out;
}

/// The box under the headline: the held-out verdict (red when the calibrated model is worse
/// on the runs the fit did not see) and the failed targets. Returns the y below it.
double drawVerdictBox(PdfDocument& doc, const json& cal, const std::optional<HeldoutJudgement>& heldout, double top) {
    // Wrapped a little narrower than the box: the glyph widths are estimates, bold ones run wide.
    const double L = PageLayout::left, R = PageLayout::right, width = 0.94 * (R - L - 6);
    const bool worse = heldout && heldout->worse;
    const std::string verdict =
        heldout ? heldout->verdict
                : "no held-out check in calibration.json (objective " + jsonText(cal, "objective") +
                      "): judged only on the runs it was fitted to";
    const std::vector<std::string> failed = listFailedTargets(cal);
    std::string targets = "all targets within their tolerances";
    if (!failed.empty()) {
        targets = "failed targets:";
        for (const auto& f : failed) targets += " " + f;
    }
    const double h = TextSize::heading, pitch = PdfDocument::kLineSpacing * h;
    const auto verdictLines = static_cast<double>(PdfDocument::wrapText(width, verdict, h, Font::SansBold).size());
    const auto targetLines = static_cast<double>(PdfDocument::wrapText(width, targets, TextSize::body).size());
    const Box box{L, top - 4.0 - pitch * verdictLines - PdfDocument::kLineSpacing * TextSize::body * targetLines, R, top};
    const Colour fill = worse ? Colour::FailFill : heldout ? Colour::PassFill : Colour::NoteFill;
    doc.fill(box, fill);
    doc.stroke(box, {worse ? Colour::Red : Colour::Grey, worse ? 1.2 : 0.5, 1});
    const double y = doc.paragraph(L + 3, top - 2.8, width, verdict, h, Font::SansBold, worse ? Colour::Red : Colour::Black);
    doc.paragraph(L + 3, y, width, targets, TextSize::body, failed.empty() ? Font::Sans : Font::SansBold,
                  failed.empty() ? Colour::Black : Colour::Red);
    return box.bottom;
}

/// Whether a warning repeats what the verdict box already says (the held-out verdict, a
/// failed target), so that the list below keeps to the rest.
bool repeatsVerdictBox(const std::string& message, const std::optional<HeldoutJudgement>& heldout) {
    if (heldout && !heldout->verdict.empty() && message.find(heldout->verdict) != std::string::npos) return true;
    return message.rfind("failed on target ", 0) == 0;
}

/// The warnings of calibration.json under the verdict box: those about one parameter are summed
/// up in one line (the parameter table's 95 % interval column shows which), the others are
/// shown, at most a few. Returns the top for the tables below.
double drawCalibrationWarnings(PdfDocument& doc, const json& cal, const std::optional<HeldoutJudgement>& heldout,
                               double top) {
    std::vector<std::string> general;
    std::size_t aboutParameters = 0;
    if (cal.contains("warnings") && cal["warnings"].is_array())
        for (const auto& w : cal["warnings"]) {
            if (!w.is_string()) continue;
            const std::string message = w.get<std::string>();
            if (repeatsVerdictBox(message, heldout)) continue;
            bool parameter = false;
            if (cal.contains("parameters") && cal["parameters"].is_array())
                for (const auto& p : cal["parameters"])
                    parameter = parameter || message.rfind(jsonText(p, "name") + ":", 0) == 0;
            if (parameter)
                ++aboutParameters;
            else
                general.push_back(message);
        }
    const std::size_t maxWarnings = 3;
    if (general.size() > maxWarnings) {
        const std::size_t more = general.size() - (maxWarnings - 1);
        general.resize(maxWarnings - 1);
        general.push_back("+" + std::to_string(more) + " more warnings in calibration.json");
    }
    if (aboutParameters > 0)
        general.push_back(std::to_string(aboutParameters) +
                          " parameters the data cannot fix separately (not fixed on the next page; the reasons are in "
                          "calibration.json)");
    double noteY = top - 3;
    for (const auto& w : general)
        noteY = doc.paragraph(PageLayout::left, noteY, PageLayout::right - PageLayout::left, "warning: " + w,
                              TextSize::small, Font::Sans, Colour::Red) -
                1.0;
    return noteY + 1.5;
}

Cell passCell(const json& target) {
    if (!target.contains("pass") || !target["pass"].is_boolean()) return {"-"};
    const bool pass = target["pass"].get<bool>();
    return {pass ? "pass" : "fail", pass ? Colour::PassFill : Colour::FailFill, Font::SansBold};
}

/// An error cell, green within the tolerance and red outside; plain when either is unknown.
Cell errorCell(double error, double tolerance) {
    if (!std::isfinite(error)) return {"-"};
    if (!std::isfinite(tolerance)) return {formatPercent(error, 2)};
    return {formatPercent(error, 2), std::abs(error) <= tolerance ? Colour::PassFill : Colour::FailFill};
}

/// A target's row label: the body lines say which mode shape they are, since the pattern is
/// judged by it.
std::string targetLabel(const std::string& name) {
    if (name == "pk1" || name == "pk2") return name + " [m/s²]";
    if (name == "pitch_hz") return "pitch [Hz], antiphase";
    if (name == "bounce_hz") return "bounce [Hz], in phase";
    return name;
}

std::vector<Cell> numericTargetRow(const std::string& name, const json& t) {
    const double tolerance = jsonNumber(t, "tolerance_pct");
    return {{targetLabel(name)},
            {formatSignificant(jsonNumber(t, "measured"), 4)},
            {formatSignificant(jsonNumber(t, "initial"), 4)},
            errorCell(jsonNumber(t, "initial_error_pct"), tolerance),
            {formatSignificant(jsonNumber(t, "calibrated"), 4), Colour::White, Font::SansBold},
            errorCell(jsonNumber(t, "error_pct"), tolerance),
            {std::isfinite(tolerance) ? "±" + formatFixed(tolerance, 1) + " %" : "-"},
            passCell(t)};
}

/// "pitch > bounce" from a features object of the record section (pitch_above_bounce), or
/// empty when the lines were not found there.
std::string lineOrder(const json& features) {
    if (!features.contains("pitch_above_bounce") || !features["pitch_above_bounce"].is_boolean()) return "";
    return features["pitch_above_bounce"].get<bool>() ? "pitch > bounce" : "pitch < bounce";
}

/// The pattern row: which line lies above in the truck, the initial and the calibrated model,
/// and whether each model has the truck's order.
std::vector<Cell> patternRow(const json& pattern, const json& record) {
    auto matchCell = [&](const char* key) -> Cell {
        if (!pattern.contains(key) || !pattern[key].is_boolean()) return {"-"};
        const bool ok = pattern[key].get<bool>();
        return {ok ? "same order" : "reversed", ok ? Colour::PassFill : Colour::FailFill};
    };
    auto modelOrder = [&](const char* model, const char* matchKey) {
        const std::string order = lineOrder(jsonMember(jsonMember(jsonMember(record, "fit"), model), "features"));
        if (!order.empty()) return order;
        const bool measuredAbove = pattern.value("measured_pitch_above_bounce", true);
        if (!pattern.contains(matchKey) || !pattern[matchKey].is_boolean()) return std::string("-");
        const bool above = pattern[matchKey].get<bool>() ? measuredAbove : !measuredAbove;
        return std::string(above ? "pitch > bounce" : "pitch < bounce");
    };
    std::string measured = "-";
    if (pattern.contains("measured_pitch_above_bounce") && pattern["measured_pitch_above_bounce"].is_boolean())
        measured = pattern["measured_pitch_above_bounce"].get<bool>() ? "pitch > bounce" : "pitch < bounce";
    return {{"line order"},
            {measured},
            {modelOrder("initial", "initial_matches")},
            matchCell("initial_matches"),
            {modelOrder("calibrated", "calibrated_matches"), Colour::White, Font::SansBold},
            matchCell("calibrated_matches"),
            {"same order"},
            passCell(pattern)};
}

/// The targets: pk1, pk2, pitch_hz and bounce_hz first, then any others, then the order of the
/// two body lines when calibration.json judges it. Returns the table's bottom.
double drawTargetTable(PdfDocument& doc, const json& cal, double top) {
    const json& targets = jsonMember(cal, "targets");
    const char* const known[] = {"pk1", "pk2", "pitch_hz", "bounce_hz"};
    std::vector<std::vector<Cell>> rows;
    for (const char* name : known)
        if (targets.contains(name)) rows.push_back(numericTargetRow(name, targets[name]));
    for (const auto& [name, t] : targets.items())
        if (std::find(std::begin(known), std::end(known), name) == std::end(known) && name != "pattern" && t.is_object())
            rows.push_back(numericTargetRow(name, t));
    if (targets.contains("pattern") && targets["pattern"].is_object())
        rows.push_back(patternRow(targets["pattern"], jsonMember(cal, "record")));
    doc.text(PageLayout::left, top - 4, "Targets (fitted half; error = (model - measured) / measured)",
             TextSize::heading, 0.0, Font::SansBold);
    return doc.table(PageLayout::left, top - 7,
                     {{"target", 34, 0}, {"measured", 24, 1}, {"initial", 24, 1}, {"error", 19, 1},
                      {"calibrated", 26, 1}, {"error", 19, 1}, {"tolerance", 20, 1}, {"pass", 14, 0.5}},
                     rows, 4.0, TextSize::table);
}

/// One sentence on the held-out half's features: the lines measured there and the calibrated
/// model's errors against them, so that the body lines are judged on unseen runs too.
std::string describeHeldoutFeatures(const json& record) {
    const json& measured = jsonMember(jsonMember(record, "measured"), "heldout");
    const json& calibrated = jsonMember(jsonMember(record, "heldout"), "calibrated");
    if (measured.empty() || calibrated.empty()) return "";
    auto hz = [](double x) { return formatFixed(x, 3) + " Hz"; };
    std::string s = "Held-out half (even runs), measured: pk1 " + formatFixed(jsonNumber(measured, "pk1_mps2"), 2) +
                    " m/s², pk2 " + formatFixed(jsonNumber(measured, "pk2_mps2"), 2) + " m/s², pitch " +
                    hz(jsonNumber(measured, "pitch_hz")) + ", bounce " + hz(jsonNumber(measured, "bounce_hz"));
    const std::string order = lineOrder(measured);
    if (!order.empty()) s += " (" + order + ")";
    s += "; calibrated model there: pk1 " + formatPercent(jsonNumber(calibrated, "pk1_error_pct"), 1) + ", pk2 " +
         formatPercent(jsonNumber(calibrated, "pk2_error_pct"), 1) + ", pitch " +
         formatPercent(jsonNumber(calibrated, "pitch_error_pct"), 1) + ", bounce " +
         formatPercent(jsonNumber(calibrated, "bounce_error_pct"), 1) + ", line order " +
         (calibrated.value("pattern_matches", false) ? "as measured" : "REVERSED") + ".";
    return s;
}

/// The pitch line is the one whose front and rear hubs move in antiphase; then the held-out
/// features. Returns the y below.
double drawTargetNotes(PdfDocument& doc, const json& cal, double top) {
    std::string note = "pitch: the body line whose front and rear hubs move in antiphase";
    note += jsonMember(cal, "targets").contains("bounce_hz") ? "; bounce: in phase." : ".";
    const std::string heldout = describeHeldoutFeatures(jsonMember(cal, "record"));
    if (!heldout.empty()) note += " " + heldout;
    return doc.paragraph(PageLayout::left, top - 2.5, PageLayout::right - PageLayout::left, note, TextSize::small,
                         Font::Sans, Colour::DarkGrey);
}

/// The span the calibration compared: the record section's window, else the signal
/// residual's (the published layout), else the whole record.
std::pair<double, double> findCalibrationWindow(const json& cal, double recordEnd_s) {
    for (const char* section : {"record", "signal_residual"}) {
        const json& s = jsonMember(cal, section);
        if (s.contains("window_s") && s["window_s"].is_array() && s["window_s"].size() == 2 &&
            s["window_s"][0].is_number() && s["window_s"][1].is_number()) {
            const double begin = s["window_s"][0].get<double>(), end = s["window_s"][1].get<double>();
            if (end > begin) return {std::max(0.0, begin), std::min(recordEnd_s, end)};
        }
    }
    return {0.0, recordEnd_s};
}

/// The FL hub's vertical force (hub frame) of the vehicle before and after updating over the
/// compared window, drawn by the loads page's panel.
void drawHubForceBeforeAfter(PdfDocument& doc, const ReportContext& c, const json& cal, const Box& box) {
    const auto& in = c.inputs;
    const std::string channel = "hub_FL_Fz";
    std::vector<LoadCurve> curves{{&*in.initial.loads, channel, channel + " before updating (simulate/loads.csv)",
                                   {Colour::Blue, 0.8, 1}}};
    std::string title = "FL hub vertical force (hub frame), before updating only (no simulate-calibrated/loads.csv)";
    if (in.calibrated && in.calibrated->loads) {
        curves.push_back({&*in.calibrated->loads, channel, channel + " after updating (simulate-calibrated/loads.csv)",
                          {Colour::Red, 0.8, 1}});
        title = "FL hub vertical force (hub frame), before and after updating";
    }
    const auto [begin, end] = findCalibrationWindow(cal, c.analysis.measured.windows.recordEnd_s);
    const auto axes = drawLoadPanel(doc, box, curves, title, channel + " [kN]", begin, end);
    if (!axes) return;
    const FeatureWindows& w = c.analysis.measured.windows;
    for (const auto& [t, label] : {std::pair<double, const char*>{w.frontImpact_s, "t_f"}, {w.rearImpact_s, "t_r"}})
        if (t >= begin && t <= end) axes->vline(t, {Colour::DarkGrey, 0.5, 2}, label);
}

/// The caption says what the objective that ran minimised, read from calibration.json.
std::string describeObjective(const std::optional<json>& cal) {
    const std::string objective = cal ? jsonText(*cal, "objective", "") : "";
    if (objective == "record") {
        std::string channels;
        for (const auto& ch : jsonMember(*cal, "record").value("channels", json::array()))
            channels += (channels.empty() ? "" : ", ") + jsonText(ch, "channel");
        return "The record objective: least squares of the low-passed records" +
               (channels.empty() ? std::string() : " (" + channels + ")") +
               " and of the features pk1, pk2 and both body lines (pitch and bounce, with their order). The odd "
               "runs' average is fitted, the even runs' average is held out: the verdict says whether the "
               "calibrated model is better or worse on the runs the fit did not see.";
    }
    if (objective == "signal")
        return "The signal objective: least squares of the spec's channels against the measured average on a window "
               "around the impacts, with pk1, pk2 and the pitch frequency within their tolerances.";
    return "The study's problem: minimise |pk1 measured - pk1 simulated| subject to the pitch frequency within 5 % "
           "and pk2 within 10 %, the contact and bushing stiffness and damping within bounds.";
}

}  // namespace

void drawCalibrationPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    std::vector<std::string> sources{"calibrate/calibration.json", "simulate/loads.csv"};
    if (in.calibrated && in.calibrated->loads) sources.push_back("simulate-calibrated/loads.csv");
    double top = drawPageFrame(doc, c, "Model updating: verdict, targets, records", describeObjective(in.calibration),
                               sources);
    if (!in.calibration) {
        drawNotRun(doc, {PageLayout::left, top - 70, PageLayout::right, top - 10}, "Calibration", in.calibrationAbsence);
        return;
    }
    const json& cal = *in.calibration;
    drawCalibrationHeadline(doc, cal, top);
    top = drawVerdictBox(doc, cal, c.analysis.heldout, top - 8);
    top = drawCalibrationWarnings(doc, cal, c.analysis.heldout, top - 1.5);
    top = drawTargetNotes(doc, cal, drawTargetTable(doc, cal, top));
    top = drawRecordTable(doc, cal, top);
    const double plotTop = top - 14, plotBottom = PageLayout::contentBottom + 12;
    if (plotTop - plotBottom >= 25)
        drawHubForceBeforeAfter(doc, c, cal, {PageLayout::plotLeft, plotBottom, PageLayout::plotRight, plotTop});
}

}  // namespace forkbench::report

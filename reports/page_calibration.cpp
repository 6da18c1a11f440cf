// The model-updating page: calibrate/calibration.json and history.csv, top to bottom the
// headline, the warnings, the targets, the parameters between their bounds and the objective
// history.
#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

Cell passCell(const json& target) {
    if (!target.contains("pass") || !target["pass"].is_boolean()) return {"-"};
    const bool pass = target["pass"].get<bool>();
    return {pass ? "pass" : "fail", pass ? Colour::PassFill : Colour::FailFill, Font::SansBold};
}

/// "algorithm cobyla, objective published, 42 evaluations, result feasible", red when not.
void drawCalibrationHeadline(PdfDocument& doc, const json& cal, double top) {
    const bool feasible = cal.contains("feasible") && cal["feasible"].is_boolean() && cal["feasible"].get<bool>();
    doc.text(PageLayout::left, top - 4,
             "algorithm " + jsonText(cal, "algorithm") + ", objective " + jsonText(cal, "objective") + ", " +
                 jsonText(cal, "evaluations") + " evaluations, result " + (feasible ? "feasible" : "NOT feasible"),
             TextSize::heading, 0.0, Font::SansBold, feasible ? Colour::Black : Colour::Red);
}

/// The warnings of calibration.json under the headline: those about one parameter are summed
/// up in one line (the parameter table's identifiable column shows which), the others are
/// shown, at most a few. Returns the top for the tables below.
double drawCalibrationWarnings(PdfDocument& doc, const json& cal, double top) {
    std::vector<std::string> general;
    std::size_t aboutParameters = 0;
    if (cal.contains("warnings") && cal["warnings"].is_array())
        for (const auto& w : cal["warnings"]) {
            if (!w.is_string()) continue;
            const std::string message = w.get<std::string>();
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
                          " parameters the data cannot fix separately (identifiable: no; the reasons are in "
                          "calibration.json)");
    double noteY = top - 9;
    for (const auto& w : general)
        noteY = doc.paragraph(PageLayout::left, noteY, PageLayout::right - PageLayout::left, "warning: " + w,
                              TextSize::small, Font::Sans, Colour::Red) -
                1.0;
    return noteY + 9;
}

/// The targets, pk1, pk2 and pitch_hz first, then any others: measured, initial and
/// calibrated value, error against its tolerance, pass. Returns the table's bottom.
double drawTargetTable(PdfDocument& doc, const json& cal, double top) {
    std::vector<std::pair<std::string, json>> orderedTargets;
    if (cal.contains("targets") && cal["targets"].is_object()) {
        for (const char* known : {"pk1", "pk2", "pitch_hz"})
            if (cal["targets"].contains(known)) orderedTargets.emplace_back(known, cal["targets"][known]);
        for (const auto& [name, t] : cal["targets"].items())
            if (name != "pk1" && name != "pk2" && name != "pitch_hz") orderedTargets.emplace_back(name, t);
    }
    std::vector<std::vector<Cell>> targets;
    for (const auto& [name, t] : orderedTargets) {
        const double error = jsonNumber(t, "error_pct");
        const double tolerance = jsonNumber(t, "tolerance_pct");
        const bool pass = t.value("pass", false);
        targets.push_back({{name},
                           {formatSignificant(jsonNumber(t, "measured"), 4)},
                           {formatSignificant(jsonNumber(t, "initial"), 4)},
                           {formatSignificant(jsonNumber(t, "calibrated"), 4)},
                           {formatPercent(error, 2), pass ? Colour::PassFill : Colour::FailFill},
                           {"±" + formatFixed(tolerance, 1) + " %"},
                           passCell(t)});
    }
    return doc.table(PageLayout::left, top - 10,
                     {{"target", 26, 0}, {"measured", 24, 1}, {"initial", 24, 1}, {"calibrated", 24, 1},
                      {"error", 22, 1}, {"tolerance", 20, 1}, {"pass", 14, 0.5}},
                     targets, 4.0, TextSize::table);
}

/// The parameters, each with a bar from its lower to its upper bound (log scale for positive
/// bounds) marking the initial and the calibrated value. Returns the table's bottom.
double drawParameterTable(PdfDocument& doc, const json& cal, double above) {
    std::vector<std::vector<Cell>> params;
    std::vector<json> shown;
    if (cal.contains("parameters") && cal["parameters"].is_array())
        for (const auto& p : cal["parameters"]) {
            const bool identifiable = p.value("identifiable", true);
            params.push_back({{jsonText(p, "name")},
                              {formatSignificant(jsonNumber(p, "lower"), 3)},
                              {formatSignificant(jsonNumber(p, "initial"), 3)},
                              {formatSignificant(jsonNumber(p, "calibrated"), 3), Colour::White, Font::SansBold},
                              {formatSignificant(jsonNumber(p, "upper"), 3)},
                              {identifiable ? "yes" : "no", identifiable ? Colour::White : Colour::FailFill},
                              {""}});
            shown.push_back(p);
        }
    const std::size_t maxRows = 24;
    capRows(params, maxRows, "calibration.json");
    const double rowHeight = 3.9, barLeft = PageLayout::left + 145, barRight = PageLayout::right - 3;
    const double paramTop = above - 8;
    doc.text(PageLayout::left, paramTop + 2.5, "Parameters (bar: lower to upper bound, log scale; ○ initial, ● calibrated)",
             TextSize::heading, 0.0, Font::SansBold);
    const double bottom =
        doc.table(PageLayout::left, paramTop,
                  {{"parameter", 50, 0}, {"lower", 17, 1}, {"initial", 17, 1}, {"calibrated", 20, 1}, {"upper", 17, 1},
                   {"identifiable", 22, 0.5}, {"", PageLayout::right - PageLayout::left - 143, 0}},
                  params, rowHeight, TextSize::table);
    for (std::size_t k = 0; k < shown.size() && k < params.size(); ++k) {
        const double lo = jsonNumber(shown[k], "lower"), hi = jsonNumber(shown[k], "upper");
        if (!(hi > lo)) continue;
        const bool useLog = lo > 0;
        auto place = [&](double v) {
            const double f = useLog ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) : (v - lo) / (hi - lo);
            return barLeft + std::clamp(f, 0.0, 1.0) * (barRight - barLeft);
        };
        const double yc = paramTop - rowHeight * (static_cast<double>(k) + 1.5);
        doc.line(barLeft, yc, barRight, yc, {Colour::Grey, 0.8, 1});
        const double initial = jsonNumber(shown[k], "initial"), calibrated = jsonNumber(shown[k], "calibrated");
        if (std::isfinite(initial)) doc.text(place(initial), yc, "○", 2.4, 0.5, Font::Sans, Colour::DarkGrey);
        if (std::isfinite(calibrated)) doc.text(place(calibrated), yc, "●", 2.4, 0.5, Font::Sans, Colour::Red);
    }
    return bottom;
}

/// The objective of every evaluation in history.csv (feasible and infeasible apart) and the
/// best feasible one so far, in `box`; a "not run" box when there is no history to plot.
void drawObjectiveHistory(PdfDocument& doc, const std::optional<CsvTable>& h, const Box& box) {
    int objective = -1;
    if (h)
        for (std::size_t k = 0; k < h->header.size() && objective < 0; ++k)
            if (h->header[k].rfind("objective", 0) == 0) objective = static_cast<int>(k);
    if (!h || objective < 0 || h->rows.empty() || box.height() < 25) {
        if (box.height() >= 25)
            drawNotRun(doc, box, "Objective history",
                       h ? "history.csv has no objective column" : "no calibrate/history.csv");
        return;
    }
    const int evaluation = h->findColumn("evaluation");
    const int feasibleColumn = h->findColumn("feasible");
    std::vector<double> xs, ys, xf, yf, bestX, bestY;
    double best = INFINITY;
    for (std::size_t r = 0; r < h->rows.size(); ++r) {
        const double x = evaluation >= 0 ? h->number(r, static_cast<std::size_t>(evaluation)) : static_cast<double>(r + 1);
        const double v = h->number(r, static_cast<std::size_t>(objective));
        const std::string f = feasibleColumn >= 0 ? h->rows[r][static_cast<std::size_t>(feasibleColumn)] : "true";
        const bool ok = f == "true" || f == "1";
        (ok ? xf : xs).push_back(x);
        (ok ? yf : ys).push_back(v);
        if (ok && v < best) best = v;
        if (std::isfinite(best)) {
            bestX.push_back(x);
            bestY.push_back(best);
        }
    }
    std::vector<double> all = ys;
    all.insert(all.end(), yf.begin(), yf.end());
    const double lo = *std::min_element(all.begin(), all.end()), hi = *std::max_element(all.begin(), all.end());
    const bool useLog = lo > 0 && hi / lo > 20;
    const double xMax = std::max({xs.empty() ? 1.0 : xs.back(), xf.empty() ? 1.0 : xf.back(), 2.0});
    Axes axes(doc, box, {0.0, xMax * 1.02, "evaluation"},
              useLog ? Axis{std::pow(10, std::floor(std::log10(lo))), std::pow(10, std::ceil(std::log10(hi))),
                            h->header[static_cast<std::size_t>(objective)], true}
                     : Axis{lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), h->header[static_cast<std::size_t>(objective)]});
    axes.drawFrame("objective per evaluation (history.csv)");
    for (std::size_t k = 0; k < xs.size(); ++k) axes.marker(xs[k], ys[k], "×", Colour::Grey, 2.2);
    for (std::size_t k = 0; k < xf.size(); ++k) axes.marker(xf[k], yf[k], "●", Colour::Blue, 1.8);
    axes.line(bestX, bestY, {Colour::Red, 1.0, 1});
    axes.legend({LegendEntry::marker("feasible", Colour::Blue, "●"),
                 LegendEntry::marker("infeasible", Colour::Grey, "×"),
                 LegendEntry::line("best feasible so far", {Colour::Red, 1, 1})},
                LegendPlace::InsideTopRight);
}

}  // namespace

void drawCalibrationPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    double top = drawPageFrame(
        doc, c, "Model updating: parameters, targets, history",
        "The study's problem: minimise |pk1 measured - pk1 simulated| subject to the pitch frequency within 5 % and "
        "pk2 within 10 %, the contact and bushing stiffness and damping within bounds. Parameters the data cannot "
        "fix are flagged not identifiable.",
        {"calibrate/calibration.json", "calibrate/history.csv", "simulate-calibrated/summary.json"});
    if (!in.calibration) {
        drawNotRun(doc, {PageLayout::left, top - 70, PageLayout::right, top - 10}, "Calibration", in.calibrationAbsence);
        return;
    }
    const json& cal = *in.calibration;
    drawCalibrationHeadline(doc, cal, top);
    top = drawCalibrationWarnings(doc, cal, top);
    const double targetsEnd = drawTargetTable(doc, cal, top);
    const double parametersEnd = drawParameterTable(doc, cal, targetsEnd);
    drawObjectiveHistory(doc, in.calibrationHistory,
                         {PageLayout::plotLeft, PageLayout::contentBottom + 14, PageLayout::plotRight, parametersEnd - 12});
}

}  // namespace forkbench::report

// The second model-updating page: the parameters of calibrate/calibration.json with their
// 95 % intervals and bounds, and the objective of every evaluation in history.csv. A page of
// its own because the record objective calibrates 15 to 25 parameters: with the verdict, the
// targets, the records and the hub force they do not fit on one page at a readable size.
#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

/// A parameter's 95 % interval [lo, hi] from "ci95", if it has one.
std::optional<std::pair<double, double>> findInterval(const json& p) {
    if (!p.contains("ci95") || !p["ci95"].is_array() || p["ci95"].size() != 2) return std::nullopt;
    const json& ci = p["ci95"];
    if (!ci[0].is_number() || !ci[1].is_number()) return std::nullopt;
    return std::pair<double, double>{ci[0].get<double>(), ci[1].get<double>()};
}

/// The interval cell: the interval when the data fix the parameter, "not fixed" when its
/// interval is null or too wide (identifiable false). calibration.json without intervals (the
/// published layout) has only the identifiability check, shown as such.
Cell intervalCell(const json& p) {
    const bool identifiable = p.value("identifiable", true);
    const auto ci = findInterval(p);
    if (!identifiable) return {"not fixed", Colour::FailFill, Font::SansBold};
    if (ci) return {formatSignificant(ci->first, 3) + " – " + formatSignificant(ci->second, 3)};
    if (p.contains("ci95")) return {"not fixed", Colour::FailFill, Font::SansBold};
    return {"identifiable"};
}

std::vector<Cell> parameterRow(const json& p) {
    return {{jsonText(p, "name")},
            {jsonText(p, "unit", "")},
            {formatSignificant(jsonNumber(p, "lower"), 3)},
            {formatSignificant(jsonNumber(p, "initial"), 3)},
            {formatSignificant(jsonNumber(p, "calibrated"), 3), Colour::White, Font::SansBold},
            {formatSignificant(jsonNumber(p, "upper"), 3)},
            intervalCell(p),
            {""}};
}

/// Row height and text size: the table's usual ones up to 18 rows, a compact set for more
/// (the record objective's 15-25 parameters), so that the objective history keeps its room.
std::pair<double, double> chooseRowSize(std::size_t rows) {
    return rows <= 18 ? std::pair<double, double>{3.9, TextSize::table} : std::pair<double, double>{3.2, TextSize::small};
}

/// The bar of one row: the span from lower to upper bound (log scale for positive bounds), the
/// 95 % interval as a thick segment, the initial (○) and the calibrated (●) value.
void drawParameterBar(PdfDocument& doc, const json& p, double left, double right, double yc, double glyph) {
    const double lo = jsonNumber(p, "lower"), hi = jsonNumber(p, "upper");
    if (!(hi > lo)) return;
    const bool useLog = lo > 0;
    auto place = [&](double v) {
        const double f = useLog ? (std::log(std::max(v, lo)) - std::log(lo)) / (std::log(hi) - std::log(lo))
                                : (v - lo) / (hi - lo);
        return left + std::clamp(f, 0.0, 1.0) * (right - left);
    };
    doc.line(left, yc, right, yc, {Colour::Grey, 0.8, 1});
    if (const auto ci = findInterval(p))
        doc.line(place(ci->first), yc, place(ci->second), yc, {Colour::Orange, 3.0, 1});
    const double initial = jsonNumber(p, "initial"), calibrated = jsonNumber(p, "calibrated");
    if (std::isfinite(initial)) doc.text(place(initial), yc, "○", glyph, 0.5, Font::Sans, Colour::DarkGrey);
    if (std::isfinite(calibrated)) doc.text(place(calibrated), yc, "●", glyph, 0.5, Font::Sans, Colour::Red);
}

/// The parameters, each with its bounds, values, 95 % interval and a bar. Returns the table's
/// bottom.
double drawParameterTable(PdfDocument& doc, const json& cal, double above) {
    std::vector<std::vector<Cell>> params;
    std::vector<json> shown;
    if (cal.contains("parameters") && cal["parameters"].is_array())
        for (const auto& p : cal["parameters"]) {
            params.push_back(parameterRow(p));
            shown.push_back(p);
        }
    const std::size_t maxRows = 40;
    capRows(params, maxRows, "calibration.json");
    const auto [rowHeight, textHeight] = chooseRowSize(params.size());
    const double widths = 44 + 13 + 16 + 16 + 18 + 16 + 34;
    const double barLeft = PageLayout::left + widths + 2, barRight = PageLayout::right - 2;
    const double paramTop = above - 8;
    doc.text(PageLayout::left, paramTop + 3, "Parameters with their 95 % intervals", TextSize::heading, 0.0,
             Font::SansBold);
    const double bottom =
        doc.table(PageLayout::left, paramTop,
                  {{"parameter", 44, 0}, {"unit", 13, 0}, {"lower", 16, 1}, {"initial", 16, 1}, {"calibrated", 18, 1},
                   {"upper", 16, 1}, {"95 % interval", 34, 0.5},
                   {"bounds", PageLayout::right - PageLayout::left - widths, 0.5}},
                  params, rowHeight, textHeight);
    // A capped table's last row is the "+N more" line: no bar for it.
    const std::size_t bars = params.size() < shown.size() ? params.size() - 1 : shown.size();
    for (std::size_t k = 0; k < bars; ++k)
        drawParameterBar(doc, shown[k], barLeft, barRight, paramTop - rowHeight * (static_cast<double>(k) + 1.5),
                         1.15 * textHeight);
    return bottom;
}

bool hasIntervals(const json& cal) {
    if (!cal.contains("parameters") || !cal["parameters"].is_array()) return false;
    return std::any_of(cal["parameters"].begin(), cal["parameters"].end(),
                       [](const json& p) { return p.is_object() && p.contains("ci95"); });
}

/// How to read the bar and the interval column, and how calibration.json computed the
/// intervals (its identifiability method) when it has them.
double drawIntervalNote(PdfDocument& doc, const json& cal, double top) {
    std::string note = "Bar: lower to upper bound (log scale for positive bounds), thick: the 95 % interval, ○ initial, "
                       "● calibrated. ";
    if (hasIntervals(cal)) {
        note += "95 % interval: the calibrated value ± 1.96 standard errors in the optimiser's coordinates (log for "
                "log-scaled parameters), mapped back";
        const json& id = cal.contains("identifiability") && cal["identifiability"].is_object() ? cal["identifiability"]
                                                                                              : json::object();
        const std::string method = jsonText(id, "method", "");
        note += method.empty() ? "" : " (" + method + ")";
        note += "; \"not fixed\": no interval, or one wider than half the bound range.";
    } else {
        note += "calibration.json has no intervals: \"identifiable\" and \"not fixed\" are its identifiability check.";
    }
    return doc.paragraph(PageLayout::left, top - 2.5, PageLayout::right - PageLayout::left, note, TextSize::small,
                         Font::Sans, Colour::DarkGrey);
}

/// Whether row `r` of history.csv is a finished, feasible evaluation. A failed simulation is
/// written with a stand-in objective (the record objective's 10): counting it as the best so
/// far would draw a best the calibration never reached.
bool isFeasibleEvaluation(const CsvTable& h, std::size_t r, int feasibleColumn, int statusColumn) {
    const std::string f = feasibleColumn >= 0 ? h.rows[r][static_cast<std::size_t>(feasibleColumn)] : "true";
    const bool ok = statusColumn < 0 || h.rows[r][static_cast<std::size_t>(statusColumn)] == "ok";
    return ok && (f == "true" || f == "1");
}

/// The objective of every evaluation in history.csv (feasible ones apart from infeasible or
/// failed ones) and the best feasible one so far, in `box`; a "not run" box when there is no
/// history to plot.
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
    const int feasibleColumn = h->findColumn("feasible"), statusColumn = h->findColumn("status");
    std::vector<double> xs, ys, xf, yf, bestX, bestY;
    double best = INFINITY;
    for (std::size_t r = 0; r < h->rows.size(); ++r) {
        const double x = evaluation >= 0 ? h->number(r, static_cast<std::size_t>(evaluation)) : static_cast<double>(r + 1);
        const double v = h->number(r, static_cast<std::size_t>(objective));
        const bool ok = isFeasibleEvaluation(*h, r, feasibleColumn, statusColumn);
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
                 LegendEntry::marker("infeasible or failed", Colour::Grey, "×"),
                 LegendEntry::line("best feasible so far", {Colour::Red, 1, 1})},
                LegendPlace::InsideTopRight);
}

}  // namespace

void drawCalibrationParametersPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    double top = drawPageFrame(
        doc, c, "Model updating: parameters and objective history",
        "The calibrated parameters between their bounds with the 95 % interval the data give each; a parameter the "
        "data cannot fix is marked not fixed: its calibrated value is one of many that fit as well. Below: the "
        "objective of every evaluation.",
        {"calibrate/calibration.json", "calibrate/history.csv"});
    if (!in.calibration) {
        drawNotRun(doc, {PageLayout::left, top - 70, PageLayout::right, top - 10}, "Calibration", in.calibrationAbsence);
        return;
    }
    const json& cal = *in.calibration;
    const double parametersEnd = drawIntervalNote(doc, cal, drawParameterTable(doc, cal, top));
    drawObjectiveHistory(doc, in.calibrationHistory,
                         {PageLayout::plotLeft, PageLayout::contentBottom + 14, PageLayout::plotRight, parametersEnd - 12});
}

}  // namespace forkbench::report

#include "reports/sensitivity_report.h"

#include "common/number_format.h"
#include "reports/pdf_plot.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace forkbench {

namespace {

using namespace plot;
using nlohmann::json;

constexpr double kLeft = 16, kRight = 196, kPlotLeft = 30, kPlotRight = 194;
constexpr int kChartsPerPage = 3;

std::string describe(const std::string& output) {
    for (const SensitivityOutput& o : sensitivityOutputs())
        if (o.column == output) return o.description;
    return output;
}

/// The index axis: [0, 1] widened to the estimates and their intervals, but no further than
/// [-0.5, 1.5]: with few base samples a bootstrap interval can reach far beyond what an
/// index can be, and its whisker is then cut at the frame.
constexpr double kAxisFloor = -0.5, kAxisCeiling = 1.5;

double number(const json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

std::pair<double, double> interval(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 2 || !j[key][0].is_number() || !j[key][1].is_number())
        return {NAN, NAN};
    return {j[key][0].get<double>(), j[key][1].get<double>()};
}

void drawFrame(PdfDocument& doc, const json& s, const std::string& generator, int page, int pages) {
    const double top = doc.height_mm();
    doc.text(kLeft, top - 13, "Sensitivity: Sobol indices of the bump test's results", TextSize::pageTitle, 0.0,
             Font::SansBold);
    const std::string caption =
        "Share of each result's variance over the design that a parameter explains alone (first order, blue) and "
        "together with its interactions (total, red), from " +
        std::to_string(s.value("runs", 0)) + " bump runs (Saltelli's design, " +
        std::to_string(s.value("base_samples", 0)) + " base samples); whiskers: 95 % bootstrap intervals over the base "
        "samples. A total index near 0 means the result does not depend on the parameter within its range; total "
        "well above first order means it acts through interactions.";
    doc.paragraph(kLeft, top - 18, kRight - kLeft, caption, TextSize::body, Font::Sans, Colour::DarkGrey);
    doc.line(kLeft, 17.5, kRight, 17.5, {Colour::Grey, 0.4, 1});
    doc.text(kLeft, 14.5, "Data: sensitivity.json of " + s.value("plan", std::string("the plan")), TextSize::small, 0.0,
             Font::Sans, Colour::DarkGrey);
    doc.text(kLeft, 10.5, generator, TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
    doc.text(kRight, 10.5, "page " + std::to_string(page) + " / " + std::to_string(pages), TextSize::body, 1.0,
             Font::Sans, Colour::DarkGrey);
}

void drawChart(PdfDocument& doc, const std::string& output, const json& entry, const Box& box) {
    if (entry.contains("error")) {
        doc.text(kLeft, box.top, describe(output) + " (" + output + ")", TextSize::heading, 0.0, Font::SansBold);
        doc.paragraph(kLeft, box.top - 6, kRight - kLeft, "not analysed: " + entry.value("error", std::string()),
                      TextSize::body, Font::SansItalic, Colour::DarkGrey);
        return;
    }
    const json& parameters = entry.contains("parameters") ? entry["parameters"] : json::array();
    const std::size_t n = parameters.size();
    double highest = 1.0;
    for (const json& p : parameters)
        for (const char* key : {"first_order_ci95", "total_ci95"}) {
            const auto [lo, hi] = interval(p, key);
            if (std::isfinite(hi)) highest = std::max(highest, hi);
            (void)lo;
        }
    double lowest = 0.0;
    for (const json& p : parameters)
        for (const char* key : {"first_order_ci95", "total_ci95"}) {
            const double lo = interval(p, key).first;
            if (std::isfinite(lo)) lowest = std::min(lowest, lo);
        }
    lowest = std::max(kAxisFloor, lowest < 0 ? lowest - 0.05 : 0.0);
    highest = std::min(kAxisCeiling, 1.05 * highest);
    Axes axes(doc, box, {0.0, static_cast<double>(std::max<std::size_t>(n, 1)), "", false, false},
              {lowest, highest, "Sobol index [-]"});
    axes.drawFrame(describe(output) + " (" + output + "), variance " + forkbench::formatSignificant(number(entry, "variance"), 3) +
                   ", " + std::to_string(entry.value("base_samples_used", 0)) + " base samples used");
    axes.hline(0.0, {Colour::DarkGrey, 0.4, 1});
    for (std::size_t k = 0; k < n; ++k) {
        const json& p = parameters[k];
        const double x = static_cast<double>(k);
        const struct {
            const char* value;
            const char* ci;
            double from, to;
            Colour fill;
        } bars[] = {{"first_order", "first_order_ci95", x + 0.15, x + 0.48, Colour::Blue},
                    {"total", "total_ci95", x + 0.52, x + 0.85, Colour::Red}};
        for (const auto& b : bars) {
            const double v = number(p, b.value);
            if (!std::isfinite(v)) continue;
            axes.bars({b.from, b.to}, {std::clamp(v, lowest, highest)}, b.fill, {Colour::DarkGrey, 0.3, 1});
            // The value itself, inside the frame even when the bar is cut at it.
            const double labelAt = std::min(std::max(v, 0.0), highest - 0.08 * (highest - lowest)) + 0.02 * (highest - lowest);
            axes.text(0.5 * (b.from + b.to), labelAt, forkbench::formatFixed(v, 2), TextSize::small, 0.5);
            auto [lo, hi] = interval(p, b.ci);
            lo = std::clamp(lo, lowest, highest);
            hi = std::clamp(hi, lowest, highest);
            if (std::isfinite(lo) && std::isfinite(hi)) {
                const double mid = 0.5 * (b.from + b.to), half = 0.25 * (b.to - b.from);
                axes.line({mid, mid}, {lo, hi}, {Colour::Black, 0.6, 1});
                axes.line({mid - half, mid + half}, {lo, lo}, {Colour::Black, 0.6, 1});
                axes.line({mid - half, mid + half}, {hi, hi}, {Colour::Black, 0.6, 1});
            }
        }
        // Names alternate between two lines so that long ones do not run into each other.
        doc.text(box.left + (x + 0.5) / static_cast<double>(n) * box.width(), box.bottom - (k % 2 == 0 ? 3.5 : 7.0),
                 p.value("parameter", std::string("?")), TextSize::small, 0.5);
    }
    axes.legend({LegendEntry::swatch("first order", Colour::Blue), LegendEntry::swatch("total", Colour::Red)},
                LegendPlace::AboveRow);
}

}  // namespace

const std::vector<SensitivityOutput>& sensitivityOutputs() {
    static const std::vector<SensitivityOutput> outputs{
        {"pk1_mps2", "pk1, front impact peak of FL_az"},
        {"pk2_mps2", "pk2, rebound peak of FL_az"},
        {"pitch_line_hz", "pitch line (front and rear in antiphase)"},
        {"bounce_line_hz", "bounce line (front and rear in phase)"},
        {"hub_peak_N", "largest hub force"},
        {"hub_del_m5_N", "hub vertical force DEL (m = 5, 1e6 cycles)"},
        {"stopping_distance_m", "stopping distance"},
        {"mean_deceleration_mps2", "mean fully developed deceleration"},
        {"max_lift_m", "highest lift"},
        {"peak_pressure_Pa", "peak lift pressure"},
        {"max_chain_tension_N", "largest chain tension"}};
    return outputs;
}

void writeSensitivityReport(const json& s, const std::string& pdfPath, const std::string& generator) {
    std::vector<std::pair<std::string, json>> outputs;
    const json& all = s.contains("outputs") && s["outputs"].is_object() ? s["outputs"] : json::object();
    for (const SensitivityOutput& o : sensitivityOutputs())
        if (all.contains(o.column)) outputs.emplace_back(o.column, all[o.column]);
    for (const auto& [name, entry] : all.items())
        if (describe(name) == name) outputs.emplace_back(name, entry);
    const int pages = std::max(1, static_cast<int>((outputs.size() + kChartsPerPage - 1) / kChartsPerPage));
    PdfDocument doc(pdfPath);
    for (int page = 0; page < pages; ++page) {
        doc.beginPage();
        drawFrame(doc, s, generator, page + 1, pages);
        for (int k = 0; k < kChartsPerPage; ++k) {
            const std::size_t i = static_cast<std::size_t>(page * kChartsPerPage + k);
            if (i >= outputs.size()) break;
            const double top = 240 - 72.0 * k;
            drawChart(doc, outputs[i].first, outputs[i].second, {kPlotLeft, top - 52, kPlotRight, top});
        }
    }
    doc.finish();
}

}  // namespace forkbench

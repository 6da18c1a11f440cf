#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;

namespace {

const std::vector<double>& values(const TimeHistory& h, const std::string& channel) { return h.get(channel).values; }

/// The simulation whose free fall is shaded: the updated one when there is one.
const ReportFeatures& latestSimulation(const ReportContext& c) {
    return c.analysis.calibrated ? *c.analysis.calibrated : c.analysis.initial;
}

/// Shades the free-fall plateaus of the measurement and of the latest simulation.
void shadePlateaus(const Axes& axes, const ReportContext& c) {
    for (const auto& p : c.analysis.measured.freeFall) axes.spanX(p.begin_s, p.end_s, Colour::ShadeBlue);
    for (const auto& p : latestSimulation(c).freeFall) axes.spanX(p.begin_s, p.end_s, Colour::ShadeOrange);
}

void drawImpactLines(const Axes& axes, const FeatureWindows& w) {
    axes.vline(w.frontImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_f");
    axes.vline(w.rearImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_r");
}

/// The reference channel's curves (FL_az by default): every run in grey, the average in
/// black, each simulation in its colour.
void drawFlAzCurves(const Axes& axes, const ReportContext& c) {
    const auto& in = c.inputs;
    const std::string& ref = in.dataset.test.reference_channel;
    for (const auto& run : in.dataset.runs) axes.line(run.time_s, values(run, ref), {Colour::Grey, 0.35, 1});
    axes.line(in.dataset.average.time_s, values(in.dataset.average, ref), {Colour::Black, 0.9, 1});
    for (const auto& s : listSimulations(c))
        axes.line(s.channels->time_s, values(*s.channels, ref), {s.colour, 0.9, 1});
}

/// Peak markers: measured (circle), each simulation (triangle) with its error.
void markPeaks(const Axes& axes, const ReportContext& c, bool pk1, bool annotate) {
    const auto& m = pk1 ? c.analysis.measured.pk1 : c.analysis.measured.pk2;
    axes.marker(m.time_s, m.value_mps2, "●", Colour::Black, 2.3);
    const std::size_t row = pk1 ? 0 : 1;
    int k = 0;
    for (const auto& s : listSimulations(c)) {
        const auto& p = pk1 ? s.features->pk1 : s.features->pk2;
        axes.marker(p.time_s, p.value_mps2, "▲", s.colour, 2.3);
        if (annotate) {
            // Before updating above its marker, after updating below, so that close peaks stay apart.
            const auto& f = c.analysis.features[row];
            const double error = k == 0 ? f.initialError_pct() : f.calibratedError_pct();
            axes.text(p.time_s, p.value_mps2 + (k == 0 ? 1.0 : -1.0) * axes.perMillimetreY() * 2.2,
                      "  " + f.name + " " + formatPercent(error, 1), TextSize::small, 0.0, s.colour);
        }
        ++k;
    }
}

struct ChannelAgreement {
    double rmsDifference = 0;  ///< sqrt(mean (simulated - measured)^2)
    double correlation = 0;    ///< Pearson r over the record
};

ChannelAgreement calcAgreement(const std::vector<double>& measured, const std::vector<double>& simulated) {
    double sumSq = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    const double n = static_cast<double>(measured.size());
    for (std::size_t i = 0; i < measured.size(); ++i) {
        const double x = measured[i], y = simulated[i];
        sumSq += (y - x) * (y - x);
        sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
    const double cov = sxy / n - sx * sy / n / n;
    const double var = std::max(1e-30, (sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
    return {std::sqrt(sumSq / n), cov / std::sqrt(var)};
}

std::vector<LegendEntry> flAzLegend(const ReportContext& c) {
    std::vector<LegendEntry> e{
        LegendEntry::line(std::to_string(c.inputs.dataset.runs.size()) + " measured runs", {Colour::Grey, 0.8, 1}),
        LegendEntry::line("measured average", {Colour::Black, 1.0, 1})};
    for (const auto& s : listSimulations(c)) e.push_back(LegendEntry::line(s.label, {s.colour, 1.0, 1}));
    e.push_back(LegendEntry::swatch("free fall, measured", Colour::ShadeBlue));
    const std::string which = c.analysis.calibrated ? "free fall, after updating" : "free fall, simulated";
    e.push_back(LegendEntry::swatch(latestSimulation(c).freeFall.empty() ? which + " (none)" : which, Colour::ShadeOrange));
    return e;
}

}  // namespace

void drawFlAzPage(PdfDocument& doc, const ReportContext& c) {
    const std::string& ref = c.inputs.dataset.test.reference_channel;
    const auto& in = c.inputs;
    const auto& a = c.analysis;
    const FeatureWindows& w = a.measured.windows;
    std::vector<std::string> sources{"dataset average.csv and runs/", "simulate/channels.csv", "simulate/summary.json"};
    if (in.calibrated) sources.push_back("simulate-calibrated/channels.csv");
    sources.push_back("report_data/features.csv");
    double top = drawPageFrame(
        doc, c, ref + ": measured runs, average and simulation",
        "The study's reference signal. pk1 is the largest " + ref + " in [t_f, t_r) (the first rebound after the front "
        "wheels jump the bump), pk2 the largest in [t_r + 0.2 s, t_r + 0.8 s] (the rear wheels' crossing seen at "
        "the front hub). Shaded: free-fall plateaus near -1 g, where the front axle flies. Below: the two peak "
        "windows enlarged and the feature errors against the measured average.",
        sources);

    std::vector<const std::vector<double>*> all{&values(in.dataset.average, ref)};
    for (const auto& r : in.dataset.runs) all.push_back(&values(r, ref));
    for (const auto& s : listSimulations(c)) all.push_back(&values(*s.channels, ref));
    const auto [lo, hi] = findRange(all, 0.06);
    const double end = w.recordEnd_s;

    const Box main{PageLayout::plotLeft, top - 92, PageLayout::plotRight, top - 8};
    Axes axes(doc, main, {0.0, end, "time [s]"}, {lo, hi, ref + " [m/s²]"});
    shadePlateaus(axes, c);
    axes.drawFrame(ref + " over the whole record");
    drawImpactLines(axes, w);
    drawFlAzCurves(axes, c);
    markPeaks(axes, c, true, false);
    markPeaks(axes, c, false, false);
    axes.legend(flAzLegend(c), LegendPlace::InsideTopRight);

    // The peak windows enlarged.
    const double zoomTop = main.bottom - 20, zoomBottom = zoomTop - 62;
    const double mid = 0.5 * (PageLayout::plotLeft + PageLayout::plotRight);
    struct Zoom {
        double begin, end;
        std::string title;
        bool pk1;
    };
    const Zoom zooms[] = {{w.pk1Begin_s - 0.08, w.pk1End_s, "pk1 window [t_f, t_r)", true},
                          {w.pk2Begin_s - 0.1, w.pk2End_s + 0.1, "pk2 window [t_r + 0.2 s, t_r + 0.8 s]", false}};
    for (int k = 0; k < 2; ++k) {
        const Box box = k == 0 ? Box{PageLayout::plotLeft, zoomBottom, mid - 9, zoomTop}
                               : Box{mid + 13, zoomBottom, PageLayout::plotRight, zoomTop};
        const Zoom& z = zooms[k];
        std::vector<double> inWindow;
        for (const auto* s : all)
            for (std::size_t i = 0; i < s->size(); ++i) {
                const double t = in.dataset.average.time_s.size() == s->size() ? in.dataset.average.time_s[i] : NAN;
                if (t >= z.begin && t <= z.end) inWindow.push_back((*s)[i]);
            }
        const auto [zlo, zhi] = findRange({&inWindow}, 0.08);
        Axes zoom(doc, box, {z.begin, z.end, "time [s]"}, {zlo, zhi, ref + " [m/s²]"});
        shadePlateaus(zoom, c);
        zoom.drawFrame(z.title);
        drawFlAzCurves(zoom, c);
        zoom.vline(z.pk1 ? w.pk1Begin_s : w.pk2Begin_s, {Colour::DarkGrey, 0.6, 3});
        zoom.vline(z.pk1 ? w.pk1End_s : w.pk2End_s, {Colour::DarkGrey, 0.6, 3});
        markPeaks(zoom, c, z.pk1, true);
    }
    doc.text(PageLayout::plotLeft, zoomBottom - 10,
             "● measured peak   ▲ simulated peak (coloured as its curve); dotted lines: the feature window",
             TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);

    // Feature table.
    const bool calibrated = in.calibrated.has_value();
    std::vector<TableColumn> cols{{"feature", 26, 0}, {"measured", 24, 1}, {"at [s]", 16, 1},
                                  {"simulated", 24, 1}, {"at [s]", 16, 1}, {"error", 20, 1}};
    if (calibrated) {
        cols.push_back({"after updating", 26, 1});
        cols.push_back({"error", 20, 1});
    }
    std::vector<std::vector<Cell>> rows;
    for (int k = 0; k < 2; ++k) {
        const FeatureComparison& f = a.features[static_cast<std::size_t>(k)];
        const SignalPeak& m = k == 0 ? a.measured.pk1 : a.measured.pk2;
        const SignalPeak& s = k == 0 ? a.initial.pk1 : a.initial.pk2;
        auto errorCell = [&](double e) {
            return Cell{formatPercent(e, 2), std::abs(e) <= f.tolerance_pct ? Colour::PassFill : Colour::FailFill};
        };
        std::vector<Cell> r{{f.name + " [m/s²]"}, {formatFixed(f.measured, 2)}, {formatFixed(m.time_s, 3)},
                            {formatFixed(f.initial, 2)},   {formatFixed(s.time_s, 3)}, errorCell(f.initialError_pct())};
        if (calibrated) {
            r.push_back({formatFixed(f.calibrated, 2)});
            r.push_back(errorCell(f.calibratedError_pct()));
        }
        rows.push_back(r);
    }
    const double tableTop = zoomBottom - 16;
    const double y = doc.table(PageLayout::plotLeft, tableTop, cols, rows, 4.2, TextSize::table);
    doc.paragraph(PageLayout::plotLeft, y - 2.5, PageLayout::plotRight - PageLayout::plotLeft,
                  "Error = (simulated - measured) / measured; green within the tolerance (±" +
                      formatFixed(a.features[0].tolerance_pct, 0) + " %), red outside. t_f = " +
                      formatFixed(w.frontImpact_s, 3) + " s, t_r = t_f + wheelbase / speed = " +
                      formatFixed(w.rearImpact_s, 3) + " s.",
                  TextSize::small, Font::Sans, Colour::DarkGrey);
}

void drawChannelsPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    std::vector<std::string> sources{"dataset average.csv", "simulate/channels.csv"};
    if (in.calibrated) sources.push_back("simulate-calibrated/channels.csv");
    double top = drawPageFrame(
        doc, c, "Every channel: measured against simulated",
        "All twelve rig channels (x forward, z up, gravity removed). Above each panel: the RMS of the difference "
        "simulated - measured over the record and the correlation coefficient r (before → after updating when the "
        "run updated the model). Front hubs repeat best in the test; rear channels vary more between runs.",
        sources);
    const auto sims = listSimulations(c);
    // Legend as its own row above the grid.
    {
        double x = PageLayout::plotLeft;
        const double y = top - 3;
        auto entry = [&](Colour colour, const std::string& label) {
            doc.line(x, y, x + 8, y, {colour, 1.2, 1});
            doc.text(x + 10, y, label, TextSize::body);
            x += 14 + 0.76 * TextSize::body * static_cast<double>(label.size());
        };
        entry(Colour::Black, "measured average");
        for (const auto& s : sims) entry(s.colour, s.label);
    }
    std::vector<std::string> channels;
    for (const auto& ch : in.dataset.average.channels) channels.push_back(ch.name);
    const std::size_t columns = 2;
    const std::size_t rows = (channels.size() + columns - 1) / columns;
    const double gridTop = top - 10, gridBottom = PageLayout::contentBottom + 8;
    const double pitch = (gridTop - gridBottom) / static_cast<double>(std::max<std::size_t>(rows, 1));
    const double width = (PageLayout::plotRight - PageLayout::plotLeft - 16) / 2.0;
    const double end = c.analysis.measured.windows.recordEnd_s;
    for (std::size_t k = 0; k < channels.size(); ++k) {
        const std::size_t row = k / columns, col = k % columns;
        const double left = PageLayout::plotLeft + static_cast<double>(col) * (width + 16);
        const double boxTop = gridTop - static_cast<double>(row) * pitch - 5;
        const Box box{left, boxTop - pitch + 13, left + width, boxTop};
        const std::string& name = channels[k];
        const auto& measured = in.dataset.average.get(name).values;
        std::vector<const std::vector<double>*> all{&measured};
        for (const auto& s : sims)
            if (s.channels->find(name)) all.push_back(&s.channels->get(name).values);
        const auto [lo, hi] = findRange(all, 0.05);
        // RMS of the difference and correlation per simulation, "before -> after" when updated.
        std::string rmsText, rText;
        for (const auto& sim : sims) {
            const Channel* ch = sim.channels->find(name);
            if (!ch || ch->values.size() != measured.size()) continue;
            const ChannelAgreement g = calcAgreement(measured, ch->values);
            rmsText += (rmsText.empty() ? "" : " → ") + formatFixed(g.rmsDifference, 2);
            rText += (rText.empty() ? "" : " → ") + formatFixed(g.correlation, 2);
        }
        const double statsY = box.top + 0.9 * TextSize::small + 0.5 * TextSize::small;
        if (!rmsText.empty())
            doc.text(box.right, statsY, "RMS diff " + rmsText + " m/s²,  r " + rText, TextSize::small, 1.0);
        const bool bottomRow = row + 1 == rows || k + columns >= channels.size();
        Axes axes(doc, box, {0.0, end, bottomRow ? "time [s]" : ""}, {lo, hi, "[m/s²]"}, TextSize::small);
        axes.drawFrame(name);
        axes.line(in.dataset.average.time_s, measured, {Colour::Black, 0.6, 1});
        for (const auto& s : sims)
            if (s.channels->find(name)) axes.line(s.channels->time_s, s.channels->get(name).values, {s.colour, 0.6, 1});
    }
}

}  // namespace forkbench::report

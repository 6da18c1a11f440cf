#include "reports/report_pages.h"

#include "common/errors.h"
#include "common/name_suffix.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace forkbench::report {

using namespace plot;

namespace {

/// A load channel in kN (the CSV holds N), or in any unit `scale` converts to.
std::vector<double> inKiloNewton(const Channel& c, double scale = 1e-3) {
    std::vector<double> out(c.values.size());
    std::transform(c.values.begin(), c.values.end(), out.begin(), [scale](double v) { return v * scale; });
    return out;
}

/// The values of `c` at the samples of `time_s` within [begin, end], for the y range.
std::vector<double> valuesWithin(const std::vector<double>& time_s, const std::vector<double>& c, double begin,
                                 double end) {
    std::vector<double> out;
    for (std::size_t k = 0; k < time_s.size() && k < c.size(); ++k)
        if (time_s[k] >= begin && time_s[k] <= end) out.push_back(c[k]);
    return out;
}

/// Curves of one loads.csv, each labelled with its channel name (the loads page's panels).
std::vector<LoadCurve> curvesOf(const TimeHistory& loads, const std::vector<std::pair<std::string, Pen>>& lines) {
    std::vector<LoadCurve> out;
    for (const auto& [channel, pen] : lines) out.push_back({&loads, channel, channel, pen});
    return out;
}

}  // namespace

std::optional<Axes> drawLoadPanel(PdfDocument& doc, const Box& box, const std::vector<LoadCurve>& curves,
                                  const std::string& title, const std::string& yLabel, double begin, double end) {
    std::vector<std::vector<double>> data, inSpan;
    std::vector<const LoadCurve*> present;
    for (const auto& curve : curves)
        if (const Channel* ch = curve.loads->find(curve.channel)) {
            data.push_back(inKiloNewton(*ch, curve.scale));
            inSpan.push_back(valuesWithin(curve.loads->time_s, data.back(), begin, end));
            present.push_back(&curve);
        }
    if (present.empty()) {
        drawNotRun(doc, box, title, "none of its channels is in loads.csv");
        return std::nullopt;
    }
    std::vector<const std::vector<double>*> all;
    for (const auto& d : inSpan) all.push_back(&d);
    auto [lo, hi] = findRange(all, 0.06);
    // Curves that stay within a thousandth of the unit (round-off of a load that is zero by
    // symmetry) are drawn on a one-unit axis, so the noise does not look like a signal.
    if (hi - lo < 1e-3) {
        const double mid = 0.5 * (lo + hi);
        lo = mid - 0.5;
        hi = mid + 0.5;
    }
    Axes axes(doc, box, {begin, end, "time [s]"}, {lo, hi, yLabel});
    axes.drawFrame(title);
    std::vector<LegendEntry> legend;
    for (std::size_t k = 0; k < present.size(); ++k) {
        const Pen& pen = present[k]->pen;
        axes.line(present[k]->loads->time_s, data[k], pen);
        legend.push_back(LegendEntry::line(present[k]->label, {pen.colour, 1.0, pen.style}));
    }
    axes.legend(legend, LegendPlace::AboveRow);
    return axes;
}

void drawLoadsPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    // The simulations with loads: before updating, and after when the run simulated the updated model.
    struct LoadSource {
        std::string label;
        Colour colour;
        const TimeHistory* loads;
        const nlohmann::json* summary;
    };
    std::vector<LoadSource> sources{{"before updating", Colour::Blue, &*in.initial.loads, &in.initial.summary}};
    if (in.calibrated && in.calibrated->loads)
        sources.push_back({"after updating", Colour::Red, &*in.calibrated->loads, &in.calibrated->summary});
    const LoadSource& latest = sources.back();
    const double staticFl = findSummaryNumber(*latest.summary, {"static_hub_force_N", "FL"});
    std::vector<std::string> files{"simulate/loads.csv", "simulate/summary.json (static_hub_force_N, liftoff_intervals_s)"};
    if (sources.size() > 1) files.push_back("simulate-calibrated/loads.csv and summary.json");
    double top = drawPageFrame(
        doc, c, "Loads: FL hub force, chassis interfaces",
        "|F| of the FL hub bushing (hub frame). The study sees the FL hub near its static value before the "
        "obstacle, more than four times that at the first rebound, and two intervals of zero force while the "
        "front axle flies (shaded: simulated lift-off, all tyres of the station without contact). Below: the "
        "vertical interface forces on the chassis (chassis frame) of the " +
            std::string(sources.size() > 1 ? "updated model." : "simulation."),
        files);
    const double end = c.analysis.measured.windows.recordEnd_s;
    const Box main{PageLayout::plotLeft, top - 74, PageLayout::plotRight, top - 8};
    std::vector<std::vector<double>> forces;
    for (const auto& src : sources)
        if (const Channel* hub = src.loads->find("hub_FL_Fmag")) forces.push_back(inKiloNewton(*hub));
    if (forces.size() != sources.size()) {
        drawNotRun(doc, main, "FL hub force", "loads.csv has no hub_FL_Fmag column");
    } else {
        const double s = staticFl / 1000.0;
        double highest = 4.0 * s;
        for (const auto& f : forces) highest = std::max(highest, *std::max_element(f.begin(), f.end()));
        Axes axes(doc, main, {0.0, end, "time [s]"}, {0.0, 1.12 * highest, "FL hub |F| [kN]"});
        if (latest.summary->contains("liftoff_intervals_s") && (*latest.summary)["liftoff_intervals_s"].contains("FL"))
            for (const auto& iv : (*latest.summary)["liftoff_intervals_s"]["FL"])
                if (iv.is_array() && iv.size() == 2) axes.spanX(iv[0].get<double>(), iv[1].get<double>(), Colour::ShadeOrange);
        axes.drawFrame("FL hub |F| (hub_FL_Fmag)");
        axes.vline(c.analysis.measured.windows.frontImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_f");
        axes.vline(c.analysis.measured.windows.rearImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_r");
        axes.hline(s, {Colour::Green, 0.8, 2}, "static " + formatFixed(s, 2) + " kN");
        axes.hline(4 * s, {Colour::Red, 0.8, 2}, "4 x static " + formatFixed(4 * s, 1) + " kN");
        std::vector<LegendEntry> legend;
        for (std::size_t k = 0; k < sources.size(); ++k) {
            const std::vector<double>& f = forces[k];
            const auto peak = std::max_element(f.begin(), f.end());
            const double peakTime = sources[k].loads->time_s[static_cast<std::size_t>(peak - f.begin())];
            axes.line(sources[k].loads->time_s, f, {sources[k].colour, 0.8, 1});
            axes.marker(peakTime, *peak, "▲", sources[k].colour, 2.3);
            axes.text(peakTime, *peak + (k == 0 ? 1.0 : -1.0) * 2.2 * axes.perMillimetreY(),
                      "   peak " + formatFixed(*peak, 1) + " kN = " + formatFixed(*peak / s, 2) + " x static, at " +
                          formatFixed(peakTime, 3) + " s",
                      TextSize::small, 0.0, sources[k].colour);
            legend.push_back(LegendEntry::line("|F| " + sources[k].label, {sources[k].colour, 1, 1}));
        }
        legend.push_back(LegendEntry::swatch("FL lift-off", Colour::ShadeOrange));
        axes.legend(legend, LegendPlace::AboveRow);
    }
    doc.text(PageLayout::plotLeft, main.bottom - 11,
             "Static level: the hub bushing's load at rest (the station's tyre load less the wheel assembly's weight); "
             "the study's 45.9 kN includes that weight.",
             TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);

    const TimeHistory& loads = *latest.loads;
    const Box axle{PageLayout::plotLeft, main.bottom - 80, PageLayout::plotRight, main.bottom - 28};
    const std::string chassisForce = "force on the chassis [kN]";
    drawLoadPanel(doc, axle,
                  curvesOf(loads, {{"mount_FL_Fz", {Colour::Blue, 0.7, 1}}, {"mount_FR_Fz", {Colour::Teal, 0.7, 2}},
                                   {"mount_RL_Fz", {Colour::Red, 0.7, 1}}, {"mount_RR_Fz", {Colour::Orange, 0.7, 2}},
                                   {"pivot_rear_Fz", {Colour::Purple, 0.7, 1}}}),
                  "axle mounts and rear-axle pivot, Fz", chassisForce, 0.0, end);
    const Box body{PageLayout::plotLeft, std::max(PageLayout::contentBottom + 10, axle.bottom - 76), PageLayout::plotRight,
                   axle.bottom - 22};
    drawLoadPanel(doc, body,
                  curvesOf(loads, {{"cabin_1_Fz", {Colour::Blue, 0.7, 1}}, {"cabin_2_Fz", {Colour::Teal, 0.7, 2}},
                                   {"cabin_3_Fz", {Colour::Red, 0.7, 1}}, {"cabin_4_Fz", {Colour::Orange, 0.7, 2}},
                                   {"battery_Fz", {Colour::Brown, 0.7, 1}}, {"mast_Fz", {Colour::Purple, 0.7, 1}},
                                   {"mast_Fx", {Colour::Green, 0.7, 3}}}),
                  "cabin bearings, battery and mast", chassisForce, 0.0, end);
}

void drawDurabilityPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    const std::string channel = "hub_FL_Fmag";
    double top = drawPageFrame(
        doc, c, "Durability: rainflow and damage-equivalent loads",
        "ASTM E1049-85 rainflow count of the load histories of this one bump crossing as the run's loads step "
        "counted them (simulate/loads.csv, the model before updating; ranges peak to "
        "valley, residue as half cycles). Top: the " + channel +
            " ranges and its range-mean matrix. Below: DEL = (sum n_i S_i^m / n_eq)^(1/m) per S-N exponent m, "
            "for the force magnitudes and vertical forces of every interface.",
        {"loads/rainflow.csv", "loads/range_mean.csv", "loads/del.csv"});
    if (!in.rainflow || !in.del) {
        drawNotRun(doc, {PageLayout::left, top - 80, PageLayout::right, top - 10}, "Durability (loads step)",
                   in.loadsAbsence);
        return;
    }
    const double mid = 0.5 * (PageLayout::plotLeft + PageLayout::plotRight);
    const Box histBox{PageLayout::plotLeft, top - 84, mid - 10, top - 8};
    const Box matrixBox{mid + 14, top - 84, PageLayout::plotRight - 20, top - 8};

    // Range histogram of the channel.
    const CsvTable& rf = *in.rainflow;
    const int cChannel = rf.findColumn("channel"), cRange = rf.findColumn("range"), cMean = rf.findColumn("mean"),
              cCount = rf.findColumn("count");
    if (cChannel < 0 || cRange < 0 || cMean < 0 || cCount < 0)
        throw InputError(rf.file + ": expected the columns channel,range,mean,count");
    std::vector<double> ranges, counts;
    for (std::size_t r = 0; r < rf.rows.size(); ++r)
        if (rf.rows[r][static_cast<std::size_t>(cChannel)] == channel) {
            ranges.push_back(rf.number(r, static_cast<std::size_t>(cRange)) / 1000.0);
            counts.push_back(rf.number(r, static_cast<std::size_t>(cCount)));
        }
    if (ranges.empty()) {
        drawNotRun(doc, histBox, "Rainflow histogram", "no " + channel + " rows in rainflow.csv");
    } else {
        const double maxRange = *std::max_element(ranges.begin(), ranges.end());
        const std::size_t bins = 24;
        std::vector<double> edges(bins + 1), heights(bins, 0.0);
        for (std::size_t k = 0; k <= bins; ++k) edges[k] = maxRange * static_cast<double>(k) / bins;
        for (std::size_t i = 0; i < ranges.size(); ++i)
            heights[std::min(bins - 1, static_cast<std::size_t>(ranges[i] / maxRange * bins))] += counts[i];
        const double maxCount = *std::max_element(heights.begin(), heights.end());
        Axes axes(doc, histBox, {0.0, maxRange * 1.02, "range [kN]"},
                  {0.3, std::pow(10.0, std::ceil(std::log10(maxCount) + 0.2)), "cycles", true});
        axes.drawFrame("rainflow ranges, " + channel);
        axes.bars(edges, heights, Colour::ShadeBlue, {Colour::Blue, 0.4, 1});
        double total = 0;
        for (double n : counts) total += n;
        axes.text(maxRange * 0.98, std::pow(10.0, std::log10(maxCount) + 0.05),
                  formatFixed(total, 1) + " cycles, largest " + formatFixed(maxRange, 1) + " kN", TextSize::small, 1.0);
    }

    // Range-mean matrix from range_mean.csv (non-empty cells only; the grid is uniform).
    std::vector<std::array<double, 5>> cells;  // range low/high, mean low/high, count
    if (in.rangeMean) {
        const CsvTable& rm = *in.rangeMean;
        const int ch = rm.findColumn("channel"), rl = rm.findColumn("range_low"), rh = rm.findColumn("range_high"),
                  ml = rm.findColumn("mean_low"), mh = rm.findColumn("mean_high"), n = rm.findColumn("count");
        if (ch < 0 || rl < 0 || rh < 0 || ml < 0 || mh < 0 || n < 0)
            throw InputError(rm.file + ": expected the columns channel,unit,range_low,range_high,mean_low,mean_high,count");
        for (std::size_t r = 0; r < rm.rows.size(); ++r)
            if (rm.rows[r][static_cast<std::size_t>(ch)] == channel)
                cells.push_back({rm.number(r, static_cast<std::size_t>(rl)) / 1000, rm.number(r, static_cast<std::size_t>(rh)) / 1000, rm.number(r, static_cast<std::size_t>(ml)) / 1000,
                                 rm.number(r, static_cast<std::size_t>(mh)) / 1000, rm.number(r, static_cast<std::size_t>(n))});
    }
    const double rangeStep = cells.empty() ? 0 : cells.front()[1] - cells.front()[0];
    const double meanStep = cells.empty() ? 0 : cells.front()[3] - cells.front()[2];
    if (cells.empty() || !(rangeStep > 0) || !(meanStep > 0)) {
        drawNotRun(doc, matrixBox, "Range-mean matrix",
                   in.rangeMean ? "no " + channel + " cells with a non-zero bin width" : "no loads/range_mean.csv");
    } else {
        double meanLow = INFINITY, meanHigh = -INFINITY, rangeHigh = 0, maxCount = 0;
        for (const auto& cell : cells) {
            meanLow = std::min(meanLow, cell[2]);
            meanHigh = std::max(meanHigh, cell[3]);
            rangeHigh = std::max(rangeHigh, cell[1]);
            maxCount = std::max(maxCount, cell[4]);
        }
        const auto nr = static_cast<std::size_t>(std::lround(rangeHigh / rangeStep));
        const auto nm = static_cast<std::size_t>(std::lround((meanHigh - meanLow) / meanStep));
        std::vector<std::vector<double>> z(nm, std::vector<double>(nr, NAN));  // NaN: empty, not drawn
        for (const auto& cell : cells) {
            const auto i = std::min(nm - 1, static_cast<std::size_t>(std::lround((cell[2] - meanLow) / meanStep)));
            const auto j = std::min(nr - 1, static_cast<std::size_t>(std::lround(cell[0] / rangeStep)));
            z[i][j] = cell[4];
        }
        const double zTop = std::max(1.0, std::ceil(maxCount));
        Axes axes(doc, matrixBox, {meanLow, meanHigh, "mean [kN]"}, {0.0, rangeHigh, "range [kN]"}, TextSize::small);
        axes.image(z, meanLow, meanHigh, 0.0, rangeHigh, 0.0, zTop, "cycles");
        axes.drawFrame("range-mean matrix, " + channel, false);
        doc.text(matrixBox.left, matrixBox.bottom - 14, "white: no cycles; a half cycle counts 0.5",
                 TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
    }

    // DEL table: force magnitudes and vertical forces.
    const CsvTable& del = *in.del;
    const int dChannel = del.findColumn("channel"), dExp = del.findColumn("exponent"), dNeq = del.findColumn("n_eq"),
              dDel = del.findColumn("del");
    if (dChannel < 0 || dExp < 0 || dNeq < 0 || dDel < 0)
        throw InputError(del.file + ": expected the columns channel,exponent,n_eq,del");
    std::vector<std::string> order;
    std::map<std::string, std::map<double, double>> byChannel;
    std::vector<double> exponents;
    double nEq = 0;
    for (std::size_t r = 0; r < del.rows.size(); ++r) {
        const std::string& name = del.rows[r][static_cast<std::size_t>(dChannel)];
        const bool shown = hasNameSuffix(name, "_Fmag") || hasNameSuffix(name, "_Fz") || name == "mast_Fx";
        if (!shown || name.rfind("tyre_", 0) == 0) continue;
        const double m = del.number(r, static_cast<std::size_t>(dExp));
        nEq = del.number(r, static_cast<std::size_t>(dNeq));
        if (!byChannel.count(name)) order.push_back(name);
        byChannel[name][m] = del.number(r, static_cast<std::size_t>(dDel));
        if (std::find(exponents.begin(), exponents.end(), m) == exponents.end()) exponents.push_back(m);
    }
    std::sort(exponents.begin(), exponents.end());
    std::vector<TableColumn> cols{{"channel", 40, 0}};
    for (double m : exponents) cols.push_back({"DEL m = " + formatSignificant(m, 3) + " [kN]", 32, 1});
    std::vector<std::vector<Cell>> rows;
    for (const auto& name : order) {
        std::vector<Cell> r{{name}};
        for (double m : exponents) {
            const auto it = byChannel[name].find(m);
            r.push_back({it == byChannel[name].end() ? "-" : formatFixed(it->second / 1000.0, 2)});
        }
        rows.push_back(r);
    }
    const double tableTop = histBox.bottom - 22;
    doc.text(PageLayout::left, tableTop, "Damage-equivalent loads, n_eq = " + formatSignificant(nEq, 3) + " cycles",
             TextSize::heading, 0.0, Font::SansBold);
    const double rowHeight = std::min(4.2, (tableTop - 3 - PageLayout::contentBottom - 6) / (rows.size() + 1.0));
    doc.table(PageLayout::left, tableTop - 3, cols, rows, rowHeight, std::min(TextSize::table, 0.55 * rowHeight));
}

}  // namespace forkbench::report

#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;

namespace {

struct ModeLine {
    double frequency_hz;
    std::string label;
    Colour colour;
    int style;
};

/// The labelled modes of the linearised model and the lines identified in the measurement.
std::vector<ModeLine> listModeLines(const ReportContext& c) {
    std::vector<ModeLine> lines;
    auto addModes = [&](const nlohmann::json& summary, const std::string& prefix, Colour colour) {
        for (const auto& m : summary.value("modes", nlohmann::json::array())) {
            const std::string label = m.value("label", std::string("other"));
            if (label == "other" || !m.contains("frequency_hz") || !m["frequency_hz"].is_number()) continue;
            lines.push_back({m["frequency_hz"].get<double>(), prefix + label, colour, 3});
        }
    };
    addModes(c.inputs.initial.summary, "model ", Colour::Blue);
    if (c.inputs.calibrated) addModes(c.inputs.calibrated->summary, "updated ", Colour::Red);
    if (const auto& p = c.analysis.measured.pitch) {
        lines.push_back({p->pitch_hz, "meas. pitch", Colour::Black, 2});
        lines.push_back({p->bounce_hz, "meas. bounce", Colour::Black, 2});
    }
    std::sort(lines.begin(), lines.end(), [](const ModeLine& a, const ModeLine& b) { return a.frequency_hz < b.frequency_hz; });
    return lines;
}

/// The page's data files, with the calibrated vehicle's simulation when the run made one.
std::vector<std::string> withCalibrated(const ReportContext& c, std::vector<std::string> sources) {
    if (c.inputs.calibrated) sources.insert(sources.begin() + 2, "simulate-calibrated/");
    return sources;
}

/// PSD values within [0, maxFrequency] for the range search.
std::vector<double> clipPsd(const Psd& p, double maxFrequency) {
    std::vector<double> out;
    for (std::size_t k = 1; k < p.frequency_hz.size() && p.frequency_hz[k] <= maxFrequency; ++k)
        if (p.density[k] > 0) out.push_back(p.density[k]);
    return out;
}

std::pair<double, double> logRange(const std::vector<std::vector<double>>& parts, double decadesBelowMax) {
    double hi = 0;
    for (const auto& p : parts)
        for (double v : p) hi = std::max(hi, v);
    if (!(hi > 0)) return {1e-6, 1.0};
    double lo = hi;
    for (const auto& p : parts)
        for (double v : p) lo = std::min(lo, v);
    const double top = std::pow(10.0, std::ceil(std::log10(hi) + 0.15));
    const double bottom = std::max(lo, top * std::pow(10.0, -decadesBelowMax));
    return {std::pow(10.0, std::floor(std::log10(bottom))), top};
}

void drawPsd(PdfDocument& doc, const ReportContext& c, const Box& box, double maxFrequency, bool markModes,
             const std::string& title, double decades, bool logFrequency) {
    const auto& s = c.series;
    std::vector<std::vector<double>> parts{clipPsd(s.psdMeasured, maxFrequency), clipPsd(s.psdInitial, maxFrequency)};
    if (s.psdCalibrated) parts.push_back(clipPsd(*s.psdCalibrated, maxFrequency));
    const auto [lo, hi] = logRange(parts, decades);
    const double df = s.psdMeasured.frequency_hz.size() > 1 ? s.psdMeasured.frequency_hz[1] : 1.0;
    Axes axes(doc, box, {logFrequency ? df : 0.0, maxFrequency, "frequency [Hz]", logFrequency},
              {lo, hi, "PSD [(m/s²)²/Hz]", true});
    axes.drawFrame(title);
    if (markModes) {
        // Each line gets a number at the top of the frame (lines closer than a tag's width
        // share one: roll and pitch may be a few mHz apart); a key below the legend names them.
        const auto lines = listModeLines(c);
        const double tagGap_hz = 1.4 * TextSize::small * maxFrequency / box.width();
        const double yTag = std::pow(10.0, std::log10(hi) - 0.04 * (std::log10(hi) - std::log10(lo)));
        int tag = 0;
        double keyY = box.top - 13.0;
        for (std::size_t k = 0; k < lines.size();) {
            std::size_t end = k + 1;
            while (end < lines.size() && lines[end].frequency_hz - lines[k].frequency_hz < tagGap_hz) ++end;
            ++tag;
            for (std::size_t i = k; i < end; ++i) {
                axes.vline(lines[i].frequency_hz, {lines[i].colour, 0.6, lines[i].style});
                doc.text(box.right - 50.0, keyY, std::to_string(tag), TextSize::small, 1.0, Font::SansBold,
                         lines[i].colour);
                doc.text(box.right - 48.0, keyY, lines[i].label + " " + formatFixed(lines[i].frequency_hz, 3) + " Hz",
                         TextSize::small, 0.0, Font::Sans, lines[i].colour);
                keyY -= 1.6 * TextSize::small;
            }
            const double mid = 0.5 * (lines[k].frequency_hz + lines[end - 1].frequency_hz);
            axes.text(mid + 0.45 * tagGap_hz, yTag, std::to_string(tag), TextSize::small, 0.0, Colour::DarkGrey);
            k = end;
        }
    }
    axes.line(s.psdMeasured.frequency_hz, s.psdMeasured.density, {Colour::Black, 0.9, 1});
    axes.line(s.psdInitial.frequency_hz, s.psdInitial.density, {Colour::Blue, 0.9, 1});
    if (s.psdCalibrated) axes.line(s.psdCalibrated->frequency_hz, s.psdCalibrated->density, {Colour::Red, 0.9, 1});
    std::vector<LegendEntry> legend{LegendEntry::line("measured average", {Colour::Black, 1, 1}),
                                    LegendEntry::line("simulated", {Colour::Blue, 1, 1})};
    if (s.psdCalibrated) legend.push_back(LegendEntry::line("after updating", {Colour::Red, 1, 1}));
    axes.legend(legend, markModes ? LegendPlace::InsideTopRight : LegendPlace::InsideTopRight);
}

void drawSpectrogram(PdfDocument& doc, const Spectrogram& sg, const Box& box, double maxFrequency, double top_dB,
                     const std::string& title, const FeatureWindows& w, double end) {
    if (sg.time_s.empty() || sg.frequency_hz.size() < 2) return;
    const double df = sg.frequency_hz[1] - sg.frequency_hz[0];
    const double dt = sg.time_s.size() > 1 ? sg.time_s[1] - sg.time_s[0] : 0.1;
    std::size_t bins = 0;
    while (bins < sg.frequency_hz.size() && sg.frequency_hz[bins] <= maxFrequency + 0.5 * df) ++bins;
    std::vector<std::vector<double>> z(sg.time_s.size(), std::vector<double>(bins));
    for (std::size_t i = 0; i < sg.time_s.size(); ++i)
        for (std::size_t k = 0; k < bins; ++k) z[i][k] = 10.0 * std::log10(std::max(sg.density[i][k], 1e-30));
    const double x0 = sg.time_s.front() - 0.5 * dt, x1 = sg.time_s.back() + 0.5 * dt;
    const double y0 = sg.frequency_hz.front() - 0.5 * df, y1 = sg.frequency_hz[bins - 1] + 0.5 * df;
    Axes axes(doc, box, {0.0, end, "time [s] (frame centres)"}, {0.0, maxFrequency, "frequency [Hz]"}, TextSize::small);
    axes.image(z, x0, x1, std::max(0.0, y0), y1, top_dB - 40.0, top_dB, "dB");
    axes.drawFrame(title, false);
    axes.vline(w.frontImpact_s, {Colour::White, 0.6, 2});
    axes.vline(w.rearImpact_s, {Colour::White, 0.6, 2});
}

double maxDb(const Spectrogram& sg, double maxFrequency) {
    double top = -300;
    for (std::size_t i = 0; i < sg.time_s.size(); ++i)
        for (std::size_t k = 0; k < sg.frequency_hz.size() && sg.frequency_hz[k] <= maxFrequency; ++k)
            top = std::max(top, 10.0 * std::log10(std::max(sg.density[i][k], 1e-30)));
    return std::ceil(top / 5.0) * 5.0;
}

}  // namespace

void drawSpectraPage(PdfDocument& doc, const ReportContext& c) {
    const auto& a = c.analysis;
    const ReportSeriesSettings settings;
    const std::string& ref = c.inputs.dataset.test.reference_channel;
    double top = drawPageFrame(
        doc, c, ref + " spectra: PSD with the modes, spectrogram",
        "PSD over [t_f, end of record], one Hann segment (resolution 1 / " +
            formatFixed(a.measured.windows.recordEnd_s - a.measured.windows.frontImpact_s, 2) +
            " s). The study finds two lines near 3.0 and 3.8 Hz and nothing relevant above 12 Hz; the pitch line "
            "decays more slowly and dominates. Vertical lines: the linearised model's labelled modes (dotted; red "
            "after updating) and the lines identified in the measurement (black, dashed).",
        withCalibrated(c, {"dataset average.csv", "simulate/channels.csv", "simulate/summary.json (modes)",
                           "report_data/psd_" + ref + ".csv", "report_data/spectrogram_" + ref + ".csv"}));
    const Box detail{PageLayout::plotLeft, top - 82, PageLayout::plotRight, top - 6};
    drawPsd(doc, c, detail, settings.spectrogramMax_hz, true, "PSD 0-13 Hz, modes marked", 5, false);
    const Box overview{PageLayout::plotLeft, detail.bottom - 62, PageLayout::plotRight, detail.bottom - 16};
    drawPsd(doc, c, overview, c.inputs.dataset.test.lowpass_hz, false,
            "PSD up to " + formatFixed(c.inputs.dataset.test.lowpass_hz, 0) + " Hz (the rig's low-pass), log frequency", 8,
            true);

    const double sgTop = overview.bottom - 18, sgBottom = PageLayout::contentBottom + 14;
    const double mid = 0.5 * (PageLayout::plotLeft + PageLayout::plotRight);
    const double top_dB = std::max(
        maxDb(c.series.spectrogramMeasured, settings.spectrogramMax_hz),
        maxDb(c.series.spectrogramCalibrated ? *c.series.spectrogramCalibrated : c.series.spectrogramInitial,
              settings.spectrogramMax_hz));
    const double end = a.measured.windows.recordEnd_s;
    drawSpectrogram(doc, c.series.spectrogramMeasured, {PageLayout::plotLeft, sgBottom, mid - 17, sgTop},
                    settings.spectrogramMax_hz, top_dB, "spectrogram, measured", a.measured.windows, end);
    // The simulation the reader compares against: after updating when the run made one.
    const bool updated = c.series.spectrogramCalibrated.has_value();
    drawSpectrogram(doc, updated ? *c.series.spectrogramCalibrated : c.series.spectrogramInitial,
                    {mid + 8, sgBottom, PageLayout::plotRight - 18, sgTop}, settings.spectrogramMax_hz, top_dB,
                    updated ? "spectrogram, simulated after updating" : "spectrogram, simulated", a.measured.windows,
                    end);
    doc.text(PageLayout::plotLeft, sgBottom - 12,
             "Spectrogram: Hann segments of " + formatFixed(settings.spectrogramSegment_s, 1) + " s, " +
                 formatFixed(100 * settings.spectrogramOverlap, 0) +
                 " % overlap; colour: PSD in dB re 1 (m/s²)²/Hz, a 40 dB range shared by both; dashed: t_f and t_r.",
             TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
}

void drawModesPage(PdfDocument& doc, const ReportContext& c) {
    const auto& a = c.analysis;
    const auto& s = c.series;
    std::string caption =
        "The study's mode identification (its Figure 7): the four hub vertical accelerations through one "
        "zero-phase FIR band-pass around the two low lines. Fronts in phase, rears in phase, front against rear in "
        "antiphase after the impact: that line is pitch.";
    if (s.bandpassMeasured)
        caption += " Band: centre " + formatFixed(s.bandpassMeasured->centre_hz, 2) + " Hz, width " +
                   formatFixed(s.bandpassMeasured->bandwidth_hz, 2) + " Hz, transition " +
                   formatFixed(s.bandpassMeasured->transition_hz, 2) +
                   " Hz (from the measured lines), applied to measurement and simulation alike.";
    double top = drawPageFrame(doc, c, "Modes: band-passed hubs and the mode table", caption,
                               withCalibrated(c, {"dataset average.csv", "simulate/channels.csv",
                                                  "simulate/summary.json (modes)", "report_data/bandpass_hubs.csv"}));
    const FeatureWindows& w = a.measured.windows;
    struct Hub {
        std::string name;
        Colour colour;
        int style;
    };
    // Front hubs in blues, rear hubs in reds; the right-hand hub of an axle dashed.
    std::vector<Hub> hubs;
    const TestDefinition& test = c.inputs.dataset.test;
    for (std::size_t i = 0; i < test.front_sensors.size(); ++i)
        hubs.push_back({test.front_sensors[i] + "_az", i == 0 ? Colour::Blue : Colour::Teal, i == 0 ? 1 : 2});
    for (std::size_t i = 0; i < test.rear_sensors.size(); ++i)
        hubs.push_back({test.rear_sensors[i] + "_az", i == 0 ? Colour::Red : Colour::Orange, i == 0 ? 1 : 2});
    // The simulation shown is the one after updating when the run made one.
    const std::optional<BandpassedHubs>& simulated = s.bandpassCalibrated ? s.bandpassCalibrated : s.bandpassInitial;
    const BandpassedHubs* panels[] = {s.bandpassMeasured ? &*s.bandpassMeasured : nullptr,
                                      simulated ? &*simulated : nullptr};
    const char* titles[] = {"measured average, band-passed", s.bandpassCalibrated
                                                                 ? "simulated after updating, band-passed (the same band)"
                                                                 : "simulated, band-passed (the same band)"};
    double y = top - 6;
    for (int k = 0; k < 2; ++k) {
        const Box box{PageLayout::plotLeft, y - 58, PageLayout::plotRight, y};
        y = box.bottom - 16;
        if (!panels[k]) {
            drawNotRun(doc, box, "Band-pass plot", "the measured pitch identification failed: " + a.measured.pitchError);
            continue;
        }
        const TimeHistory& h = panels[k]->hubs;
        std::vector<const std::vector<double>*> all;
        for (const auto& hub : hubs) all.push_back(&h.get(hub.name).values);
        for (const auto* p : panels)
            if (p)
                for (const auto& hub : hubs) all.push_back(&p->hubs.get(hub.name).values);
        const auto [lo, hi] = findRange(all, 0.08);
        Axes axes(doc, box, {h.time_s.front(), w.recordEnd_s, "time [s]"}, {lo, hi, "band-passed a_z [m/s²]"});
        axes.drawFrame(titles[k]);
        axes.vline(w.frontImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_f");
        axes.vline(w.rearImpact_s, {Colour::DarkGrey, 0.5, 2}, "t_r");
        std::vector<LegendEntry> legend;
        for (const auto& hub : hubs) {
            axes.line(h.time_s, h.get(hub.name).values, {hub.colour, 0.8, hub.style});
            legend.push_back(LegendEntry::line(hub.name, {hub.colour, 1.0, hub.style}));
        }
        axes.legend(legend, LegendPlace::AboveRow);
    }

    // Identification evidence: the same method on the measurement and on each simulation.
    const double tableTop = y + 4;
    std::vector<std::pair<std::string, const ReportFeatures*>> sources{{"measured", &a.measured},
                                                                       {"simulated", &a.initial}};
    if (a.calibrated) sources.emplace_back("updated", &*a.calibrated);
    auto row = [&](const std::string& name, auto get) {
        std::vector<Cell> cells{{name}};
        for (const auto& source : sources) cells.push_back(source.second->pitch ? get(*source.second->pitch) : Cell{"-"});
        return cells;
    };
    auto fixedCell = [](double x, int decimals) { return Cell{formatFixed(x, decimals)}; };
    std::vector<std::vector<Cell>> rows{
        row("pitch line [Hz]", [&](const PitchIdentification& p) { return fixedCell(p.pitch_hz, 3); }),
        row("bounce line [Hz]", [&](const PitchIdentification& p) { return fixedCell(p.bounce_hz, 3); }),
        row("pitch: front-rear [deg]", [&](const PitchIdentification& p) { return fixedCell(p.pitch.frontRearPhase_deg, 0); }),
        row("bounce: front-rear [deg]",
            [&](const PitchIdentification& p) { return fixedCell(p.bounce.frontRearPhase_deg, 0); }),
        row("pitch: FL-FR, RL-RR [deg]",
            [&](const PitchIdentification& p) {
                return Cell{formatFixed(p.pitch.frontPairPhase_deg, 0) + ", " + formatFixed(p.pitch.rearPairPhase_deg, 0)};
            }),
        row("pitch damping ratio", [&](const PitchIdentification& p) { return fixedCell(p.pitch.dampingRatio, 3); }),
        row("fit R² (band-passed)", [&](const PitchIdentification& p) { return fixedCell(p.fitExplainedFraction, 3); }),
        row("pattern consistent",
            [&](const PitchIdentification& p) {
                return Cell{p.patternConsistent ? "yes" : "no", p.patternConsistent ? Colour::PassFill : Colour::FailFill};
            }),
    };
    std::vector<TableColumn> evidenceColumns{{"", sources.size() > 2 ? 40.0 : 46.0, 0}};
    for (const auto& source : sources) evidenceColumns.push_back({source.first, 19.5, 1});
    doc.text(PageLayout::left, tableTop, "Identified lines (band-pass phase)", TextSize::heading, 0.0, Font::SansBold);
    double yEnd = doc.table(PageLayout::left, tableTop - 3, evidenceColumns, rows, 4.0, TextSize::table);
    for (const auto& source : sources)
        if (!source.second->pitch)
            yEnd = doc.paragraph(PageLayout::left, yEnd - 2, 90, source.first + ": " + source.second->pitchError,
                                 TextSize::small);

    std::vector<std::vector<Cell>> modes;
    int n = 0;
    for (const auto& m : c.inputs.initial.summary.value("modes", nlohmann::json::array())) {
        const std::string label = m.value("label", std::string("other"));
        const Colour fill = label == "other" ? Colour::White : Colour::HeaderFill;
        auto number = [&](const char* key, int decimals) {
            return Cell{m.contains(key) && m[key].is_number() ? formatFixed(m[key].get<double>(), decimals) : "-", fill};
        };
        std::vector<Cell> r{{std::to_string(++n), fill}, {label, fill, label == "other" ? Font::Sans : Font::SansBold},
                            number("frequency_hz", 3), number("undamped_hz", 3), number("damping_ratio", 3)};
        if (c.inputs.calibrated) {
            // The updated model's mode of the same label (bounce, pitch, roll are unique).
            Cell updated{"-", fill};
            if (label != "other")
                for (const auto& u : c.inputs.calibrated->summary.value("modes", nlohmann::json::array()))
                    if (u.value("label", std::string()) == label && u.contains("frequency_hz") &&
                        u["frequency_hz"].is_number())
                        updated = {formatFixed(u["frequency_hz"].get<double>(), 3), fill, Font::SansBold, Colour::Red};
            r.push_back(updated);
        }
        modes.push_back(r);
    }
    const double modesLeft = c.inputs.calibrated ? 118 : 112;
    std::vector<TableColumn> modeColumns{
        {"", 6, 1}, {"label", 14, 0}, {"f_d [Hz]", 15, 1}, {"f_n [Hz]", 15, 1}, {"zeta", 12, 1}};
    if (c.inputs.calibrated) modeColumns.push_back({"updated", 16, 1});
    doc.text(modesLeft, tableTop, "Linearised model, modes < 30 Hz", TextSize::heading, 0.0, Font::SansBold);
    doc.table(modesLeft, tableTop - 3, modeColumns, modes, 3.6, TextSize::table);
    doc.paragraph(modesLeft, tableTop - 3 - 3.6 * (static_cast<double>(modes.size()) + 1) - 2,
                  PageLayout::right - modesLeft,
                  std::string("f_d damped, f_n undamped frequency, zeta damping ratio") +
                      (c.inputs.calibrated ? "; updated: f_d of the updated model's mode of that label" : ""),
                  TextSize::small, Font::Sans, Colour::DarkGrey);
}

}  // namespace forkbench::report

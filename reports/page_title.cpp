#include "reports/report_pages.h"

#include <cmath>
#include <filesystem>

namespace forkbench::report {

using namespace plot;
namespace fs = std::filesystem;

namespace {

/// The path shown for an input: relative to the folder above its vehicle or dataset folder.
std::string shortName(const std::string& file, const ReportInputs& in) {
    for (const std::string& root : {fs::path(in.manifest.vehicleFile).parent_path().parent_path().string(),
                                    fs::path(in.manifest.testFolder).parent_path().string()}) {
        const fs::path rel = fs::path(file).lexically_relative(root);
        if (!rel.empty() && rel.native().rfind("..", 0) != 0) return rel.string();
    }
    return fs::path(file).filename().string();
}

Cell passCell(bool pass, bool available) {
    if (!available) return {"-"};
    return {pass ? "pass" : "fail", pass ? Colour::PassFill : Colour::FailFill, Font::SansBold};
}

std::string decimalsFor(const FeatureComparison& f, double x) { return formatFixed(x, f.unit == "Hz" ? 3 : 2); }

}  // namespace

void drawTitlePage(PdfDocument& doc, const ReportContext& c) {
    const ReportInputs& in = c.inputs;
    const ReportAnalysis& a = c.analysis;
    const double L = PageLayout::left, R = PageLayout::right;
    const double top = doc.height_mm();
    doc.text(L, top - 18, "forkbench virtual test report", TextSize::title, 0.0, Font::SansBold);
    doc.text(L, top - 27, in.manifest.vehicleName + " over " + in.manifest.testName, 1.3 * TextSize::heading, 0.0, Font::Sans,
             Colour::DarkGrey);

    // The verdict in one sentence.
    const double verdictTop = top - 34;
    const std::size_t verdictLines = PdfDocument::wrapText(R - L - 6, a.verdict, TextSize::heading, Font::SansBold).size();
    const Box verdictBox{L, verdictTop - 6.0 - PdfDocument::kLineSpacing * TextSize::heading * static_cast<double>(verdictLines), R,
                         verdictTop};
    // A calibration worse on held-out data colours the whole sentence: it is the first thing to know.
    const bool heldoutWorse = a.heldout && a.heldout->worse;
    doc.fill(verdictBox, heldoutWorse ? Colour::FailFill : Colour::NoteFill);
    doc.stroke(verdictBox, {heldoutWorse ? Colour::Red : Colour::Grey, 0.5, 1});
    doc.paragraph(L + 3, verdictTop - 3.5, R - L - 6, a.verdict, TextSize::heading, Font::SansBold);

    // What was run on what.
    const TestDefinition& t = in.dataset.test;
    const double rowH = 4.0, textH = TextSize::table;
    std::vector<std::vector<Cell>> run{
        {{"vehicle"}, {in.vehicle.name + ": " + formatFixed(in.vehicle.totalMass_kg(), 0) + " kg, wheelbase " +
                           formatFixed(in.vehicle.wheelbase_m(), 3) + " m (" +
                           shortName(in.manifest.vehicleFile, in) + ")"}},
        {{"test"}, {t.name + ": " + formatFixed(t.speed_kmh, 1) + " km/h over a " +
                        formatFixed(1000 * t.obstacle.height_m, 0) + " mm " + toString(t.obstacle.shape) +
                        ", front impact at " + formatFixed(t.front_impact_time_s, 3) + " s"}},
        {{"dataset"}, {std::to_string(in.dataset.runs.size()) + " runs and their average, " +
                           formatFixed(t.sample_rate_hz, 0) + " Hz, low-pass " + formatFixed(t.lowpass_hz, 0) +
                           " Hz, " + formatFixed(t.record_length_s, 2) + " s record (" +
                           fs::path(in.manifest.testFolder).filename().string() + ")"}},
        {{"run made"}, {in.manifest.createdUtc + " by forkbench " + in.manifest.forkbenchVersion + ", git revision " +
                            in.manifest.gitRevision}},
        {{"report made"}, {c.generatedUtc + " by " + c.generator}},
    };
    double y = doc.table(L, verdictBox.bottom - 5, {{"run", 28, 0}, {"", R - L - 28, 0}}, run, rowH, textH);

    // Key figures: features and static loads.
    const bool calibrated = in.calibrated.has_value();
    const std::string& ref = in.dataset.test.reference_channel;
    std::vector<TableColumn> cols{{"feature (" + ref + ")", 34, 0}, {"measured", 22, 1}, {"simulated", 22, 1},
                                  {"error", 18, 1},           {"pass", 12, 0.5}};
    if (calibrated) {
        cols.push_back({"after updating", 26, 1});
        cols.push_back({"error", 18, 1});
        cols.push_back({"pass", 12, 0.5});
    }
    cols.push_back({"tolerance", 20, 1});
    std::vector<std::vector<Cell>> rows;
    for (const auto& f : a.features) {
        std::vector<Cell> r{{f.name + " [" + (f.unit == "Hz" ? "Hz" : "m/s²") + "]"},
                            {decimalsFor(f, f.measured)},
                            {decimalsFor(f, f.initial)},
                            {formatPercent(f.initialError_pct(), 2)},
                            passCell(f.initialPasses(), std::isfinite(f.initialError_pct()))};
        if (calibrated) {
            r.push_back({decimalsFor(f, f.calibrated)});
            r.push_back({formatPercent(f.calibratedError_pct(), 2)});
            r.push_back(passCell(f.calibratedPasses(), std::isfinite(f.calibratedError_pct())));
        }
        r.push_back({"±" + formatFixed(f.tolerance_pct, 0) + " %"});
        rows.push_back(r);
    }
    doc.text(L, y - 5, "Features", TextSize::heading, 0.0, Font::SansBold);
    y = doc.table(L, y - 8, cols, rows, rowH, textH);
    y = doc.paragraph(L, y - 1.5, R - L,
                      "pk1, pk2: " + ref + " maxima in [t_f, t_r) and [t_r + 0.2 s, t_r + 0.8 s]; pitch: measured by "
                      "band-pass phase identification, simulated from the linearised mode labelled pitch.",
                      TextSize::small, Font::Sans, Colour::DarkGrey);

    std::vector<std::vector<Cell>> statics;
    // Every wheel station of the vehicle (summary.json's static_hub_force_N, by name).
    std::vector<std::string> stations;
    if (const auto it = in.initial.summary.find("static_hub_force_N"); it != in.initial.summary.end() && it->is_object())
        for (const auto& item : it->items()) stations.push_back(item.key());
    for (const std::string& station : stations) {
        const double hub = findSummaryNumber(in.initial.summary, {"static_hub_force_N", station});
        const double tyre = findSummaryNumber(in.initial.summary, {"static_tyre_load_N", station});
        if (!std::isfinite(hub) && !std::isfinite(tyre)) continue;
        statics.push_back({{station}, {formatFixed(hub / 1000, 2) + " kN"}, {formatFixed(tyre / 1000, 2) + " kN"}});
    }
    const double total = findSummaryNumber(in.initial.summary, {"static_total_tyre_load_N"});
    const double weight = findSummaryNumber(in.initial.summary, {"weight_N"});
    statics.push_back({{"sum / weight"}, {""}, {formatFixed(total / 1000, 2) + " / " + formatFixed(weight / 1000, 2) + " kN"}});
    doc.text(L, y - 5, "Static loads (simulated, at rest)", TextSize::heading, 0.0, Font::SansBold);
    y = doc.table(L, y - 8, {{"station", 26, 0}, {"hub |F|", 26, 1}, {"tyre load", 40, 1}}, statics, rowH, textH);

    // Steps of the run.
    std::vector<std::vector<Cell>> steps;
    for (auto s : in.manifest.steps) {
        // Result files of a step this run did not make (a later `forkbench calibrate --out RUN/calibrate`).
        const bool foreign = s.status != "done" && ((s.name == "calibrate" && in.calibration) ||
                                                     (s.name == "diagnose" && in.diagnosis) ||
                                                     (s.name == "simulate-calibrated" && in.calibrated));
        if (foreign) s.summary = "its files in " + s.folder + "/ were not made by this run; shown as found";
        const Cell status = s.status == "done"     ? Cell{"done", Colour::PassFill}
                            : s.status == "failed" ? Cell{"failed", Colour::FailFill, Font::SansBold}
                                                   : Cell{"not run", Colour::NoteFill};
        steps.push_back({{s.name}, status, {s.summary}});
    }
    doc.text(L, y - 5, "Steps", TextSize::heading, 0.0, Font::SansBold);
    y = doc.table(L, y - 8, {{"step", 32, 0}, {"status", 16, 0.5}, {"summary", R - L - 48, 0}}, steps, rowH, TextSize::small);

    // Input files with their hashes.
    std::vector<std::vector<Cell>> inputs;
    for (const auto& i : in.manifest.inputs)
        inputs.push_back({{i.role}, {shortName(i.file, in)}, {i.sha256, Colour::White, Font::Mono}});
    doc.text(L, y - 5, "Input files (SHA-256)", TextSize::heading, 0.0, Font::SansBold);
    doc.table(L, y - 8, {{"role", 27, 0}, {"file", 55, 0}, {"SHA-256", R - L - 82, 0}}, inputs, 3.3, TextSize::mono);

    doc.line(PageLayout::left, 17.5, PageLayout::right, 17.5, {Colour::Grey, 0.4, 1});
    doc.text(L, 14.5, "Data: run.json (inputs, hashes, steps), simulate/summary.json, report_data/features.csv",
             TextSize::small,
             0.0, Font::Sans, Colour::DarkGrey);
    doc.text(L, 10.5, c.generator + "  |  run folder " + fs::path(in.runFolder).lexically_normal().string(), TextSize::small, 0.0,
             Font::Sans, Colour::DarkGrey);
    doc.text(R, 10.5, "page 1 / " + std::to_string(c.pageCount), TextSize::body, 1.0, Font::Sans, Colour::DarkGrey);
}

}  // namespace forkbench::report

// The calibration page's record table: per channel and half, the RMS of (model - measured)
// before and after, the correlation, and the high band's relative envelope error, with the
// summary row the held-out verdict compares.
#include "reports/page_calibration_records.h"

#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

/// The calibrated value against the initial one: green when the residual fell, red when it rose.
Cell residualCell(double initial, double calibrated, int decimals) {
    const Colour fill = !(std::isfinite(initial) && std::isfinite(calibrated)) ? Colour::White
                        : calibrated <= initial                                ? Colour::PassFill
                                                                               : Colour::FailFill;
    return {formatFixed(calibrated, decimals), fill, Font::SansBold};
}

/// The change of a residual in percent, "-" when it cannot be formed.
Cell changeCell(double initial, double calibrated) {
    if (!(std::isfinite(initial) && std::isfinite(calibrated)) || initial == 0) return {"-"};
    return {formatPercent(100.0 * (calibrated / initial - 1.0), 1)};
}

/// The high band's relative envelope error, "initial → calibrated", coloured as a residual;
/// "-" when the objective had no high band.
Cell highBandCell(double initial, double calibrated) {
    if (!(std::isfinite(initial) && std::isfinite(calibrated))) return {"-"};
    Cell c = residualCell(initial, calibrated, 2);
    c.text = formatFixed(initial, 2) + " → " + formatFixed(calibrated, 2);
    return c;
}

std::vector<Cell> channelRow(const std::string& channel, const std::string& half, const json& h) {
    const double before = jsonNumber(h, "rms_initial_mps2"), after = jsonNumber(h, "rms_calibrated_mps2");
    return {{channel},
            {half},
            {formatFixed(jsonNumber(h, "measured_rms_mps2"), 3)},
            {formatFixed(before, 3)},
            residualCell(before, after, 3),
            changeCell(before, after),
            {formatFixed(jsonNumber(h, "correlation_initial"), 3)},
            {formatFixed(jsonNumber(h, "correlation_calibrated"), 3), Colour::White, Font::SansBold},
            highBandCell(jsonNumber(h, "high_band_relative_rms_initial"),
                         jsonNumber(h, "high_band_relative_rms_calibrated"))};
}

/// The summary row of one half: the relative RMS residual over all channels (the square root
/// of the record's relative mean square), the number the held-out verdict compares.
std::vector<Cell> relativeRow(const std::string& half, const json& halfJson) {
    auto relative = [&](const char* model) {
        const double ms = jsonNumber(jsonMember(halfJson, model), "relative_mean_square");
        return ms >= 0 ? std::sqrt(ms) : NAN;
    };
    const double before = relative("initial"), after = relative("calibrated");
    auto highBand = [&](const char* model) {
        const double ms = jsonNumber(jsonMember(halfJson, model), "high_band_relative_mean_square");
        return ms >= 0 ? std::sqrt(ms) : NAN;
    };
    return {{"all, relative", Colour::White, Font::SansItalic}, {half}, {"1"}, {formatFixed(before, 3)},
            residualCell(before, after, 3), changeCell(before, after), {""}, {""},
            highBandCell(highBand("initial"), highBand("calibrated"))};
}

}  // namespace

/// Before and after for every channel of the record section, on the fitted and the held-out
/// half. Returns the table's bottom; a note when calibration.json has no record section.
double drawRecordTable(PdfDocument& doc, const json& cal, double top) {
    const json& record = jsonMember(cal, "record");
    const std::string heading = "Records: RMS of (model - measured) [m/s²] and correlation r, initial → calibrated";
    doc.text(PageLayout::left, top - 5, heading, TextSize::heading, 0.0, Font::SansBold);
    if (!record.contains("channels") || !record["channels"].is_array() || record["channels"].empty())
        return doc.paragraph(PageLayout::left, top - 9, PageLayout::right - PageLayout::left,
                             "calibration.json has no record section (objective " + jsonText(cal, "objective") +
                                 "): no comparison of the records before and after.",
                             TextSize::body, Font::SansItalic, Colour::DarkGrey);
    const std::string fit = "fitted (odd runs)", heldout = "held out (even runs)";
    std::vector<std::vector<Cell>> rows;
    for (const char* half : {"fit", "heldout"}) {
        for (const auto& ch : record["channels"])
            rows.push_back(channelRow(jsonText(ch, "channel"), half == std::string("fit") ? fit : heldout,
                                      jsonMember(ch, half)));
        rows.push_back(relativeRow(half == std::string("fit") ? fit : heldout, jsonMember(record, half)));
    }
    const double bottom = doc.table(PageLayout::left, top - 8,
                                    {{"channel", 17, 0}, {"half", 32, 0}, {"meas. RMS", 19, 1},
                                     {"initial", 16, 1}, {"calibrated", 18, 1}, {"change", 14, 1},
                                     {"r initial", 16, 1}, {"r calibrated", 20, 1}, {"high band", 28, 1}},
                                    rows, 3.8, TextSize::table);
    std::string note = "Low-passed records on the window";
    const json& window = record.contains("window_s") ? record["window_s"] : json();
    if (window.is_array() && window.size() == 2 && window[0].is_number() && window[1].is_number())
        note += " " + formatFixed(window[0].get<double>(), 3) + " to " + formatFixed(window[1].get<double>(), 3) + " s";
    note += "; green: the residual fell, red: it rose. \"all, relative\": sqrt of the mean over the channels of "
            "(RMS residual / measured RMS)², the held-out verdict's measure. \"high band\": the RMS error of the "
            "energy envelopes above 40 Hz (the impacts' ringing, in octaves to the rig's low-pass) over the measured "
            "envelopes' RMS, initial → calibrated; a rise there is a WORSE verdict too.";
    return doc.paragraph(PageLayout::left, bottom - 2.5, PageLayout::right - PageLayout::left, note, TextSize::small,
                         Font::Sans, Colour::DarkGrey);
}

}  // namespace forkbench::report

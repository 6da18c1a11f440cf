// The diagnosis's second page: does the cause show its own physics? Top to bottom: the
// level inside the shown candidate's signature band (measured held-out average, base,
// extended) over the compared window with the signature's windows shaded; every candidate
// with its overall and signature gains, its absorbing, control and signature checks and why
// it was not named; the controls with their free base terms.
#include "reports/page_json_cells.h"
#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;
using nlohmann::json;

namespace {

/// The signature level plot from diagnose/signature.csv; returns the bottom of what it drew.
double drawSignaturePlot(PdfDocument& doc, const ReportContext& c, const json& d, double top) {
    const Box box{PageLayout::plotLeft, top - 62, PageLayout::plotRight, top - 8};
    const json plotInfo = d.value("signature_plot", json());
    const auto& csv = c.inputs.diagnosisSignature;
    if (!plotInfo.is_object() || !csv) {
        drawNotRun(doc, {PageLayout::left, box.bottom, PageLayout::right, top - 2}, "The signature plot",
                   "diagnose/signature.csv is absent (no candidate was assessed)");
        return box.bottom - 10;
    }
    const int ct = csv->findColumn("time_s"), cm = csv->findColumn("measured_heldout [m/s^2]"),
              cb = csv->findColumn("base [m/s^2]"), ce = csv->findColumn("extended [m/s^2]"),
              cw = csv->findColumn("in_signature");
    if (ct < 0 || cm < 0 || cb < 0 || ce < 0 || cw < 0) {
        drawNotRun(doc, {PageLayout::left, box.bottom, PageLayout::right, top - 2}, "The signature plot",
                   csv->file + " lacks a column (time_s, measured_heldout, base, extended, in_signature)");
        return box.bottom - 10;
    }
    std::vector<double> t, m, b, e, w;
    for (std::size_t r = 0; r < csv->rows.size(); ++r) {
        t.push_back(csv->number(r, static_cast<std::size_t>(ct)));
        m.push_back(csv->number(r, static_cast<std::size_t>(cm)));
        b.push_back(csv->number(r, static_cast<std::size_t>(cb)));
        e.push_back(csv->number(r, static_cast<std::size_t>(ce)));
        w.push_back(csv->number(r, static_cast<std::size_t>(cw)));
    }
    if (t.size() < 2) return box.bottom - 10;
    const auto [lo, hi] = findRange({&m, &b, &e}, 0.08);
    const std::string model = jsonText(plotInfo, "model", "");
    const bool named = plotInfo.value("named", false);
    Axes axes(doc, box, {t.front(), t.back(), "time [s]"}, {std::min(0.0, lo), hi, "level in the band [m/s²]"});
    std::string channels;
    if (plotInfo.contains("channels"))
        for (const auto& ch : plotInfo["channels"]) channels += (channels.empty() ? "" : ", ") + ch.get<std::string>();
    axes.drawFrame((named ? "Named cause " : "Best candidate (not named) ") + model + ": its signature, " +
                   jsonText(plotInfo, "band", "") + " on " + channels);
    for (std::size_t k = 0; k < w.size();) {  // the signature's windows, shaded
        if (w[k] < 0.5) {
            ++k;
            continue;
        }
        std::size_t j = k;
        while (j < w.size() && w[j] >= 0.5) ++j;
        axes.spanX(t[k], t[std::min(j, t.size() - 1)], Colour::ShadeOrange);
        k = j;
    }
    axes.line(t, m, {Colour::Black, 0.6, 1});
    axes.line(t, b, {Colour::Blue, 0.6, 1});
    axes.line(t, e, {Colour::Red, 0.6, 1});
    axes.legend({LegendEntry::line("measured (held-out even runs)", {Colour::Black, 0.6, 1}),
                 LegendEntry::line("base model", {Colour::Blue, 0.6, 1}),
                 LegendEntry::line("with " + model, {Colour::Red, 0.6, 1}),
                 LegendEntry::swatch("signature windows", Colour::ShadeOrange)},
                LegendPlace::InsideTopRight);
    return box.bottom - 10;
}

std::string yesNo(const json& v) { return v.is_boolean() ? (v.get<bool>() ? "yes" : "no") : "-"; }

/// One row per candidate: gains, checks, reasons.
double drawCheckTable(PdfDocument& doc, const json& d, const std::string& cause, double y) {
    std::vector<std::vector<Cell>> rows;
    std::vector<std::string> reasons;
    if (d.contains("candidates") && d["candidates"].is_array())
        for (const auto& cand : d["candidates"]) {
            const std::string id = jsonText(cand, "id");
            const Colour fill = id == cause ? Colour::PassFill : Colour::White;
            const json sig = cand.value("signature", json());
            const json control = cand.value("control", json());
            const bool absorbing = cand.contains("absorbing") && cand["absorbing"].is_array() && !cand["absorbing"].empty();
            rows.push_back({{id, fill, id == cause ? Font::SansBold : Font::Sans},
                            {formatPercent(jsonNumber(cand, "heldout_residual_gain_pct"), 1), fill},
                            {sig.is_object() ? formatPercent(jsonNumber(sig, "heldout_gain_pct"), 1) : "-", fill},
                            {sig.is_object() ? jsonText(sig, "compared_band", "") : "-", fill},
                            {absorbing ? "yes" : "no", absorbing ? Colour::FailFill : fill},
                            {control.is_object() ? yesNo(control.value("beaten", json())) : "no control", fill},
                            {yesNo(cand.value("significant", json())), fill},
                            {yesNo(cand.value("physical", json())), fill}});
            if (cand.contains("rejected_because") && cand["rejected_because"].is_array())
                for (const auto& r : cand["rejected_because"])
                    if (r.is_string()) reasons.push_back(id + ": " + r.get<std::string>());
        }
    capRows(rows, 10, "diagnosis.json");
    doc.text(PageLayout::left, y, "Candidates: held-out gain overall and inside the signature, and the checks",
             TextSize::heading, 0.0, Font::SansBold);
    double bottom = doc.table(PageLayout::left, y - 3,
                              {{"extension", 36, 0}, {"gain", 17, 1}, {"in signature", 20, 1}, {"band", 28, 0},
                               {"absorbing", 17, 0}, {"beats control", 21, 0}, {"significant", 19, 0}, {"physical", 17, 0}},
                              rows.empty() ? std::vector<std::vector<Cell>>{{{"none assessed"}}} : rows, 3.8,
                              TextSize::table);
    if (reasons.size() > 8) {
        const std::size_t more = reasons.size() - 7;
        reasons.resize(7);
        reasons.push_back("... " + std::to_string(more) + " more in diagnosis.json");
    }
    for (const std::string& r : reasons) {
        bottom -= 1;
        bottom = doc.paragraph(PageLayout::left, bottom - 2, PageLayout::right - PageLayout::left, r, TextSize::small);
    }
    return bottom;
}

/// The controls: free terms and held-out gain.
double drawControlTable(PdfDocument& doc, const json& d, double y) {
    std::vector<std::vector<Cell>> rows;
    const json controls = d.value("controls", json::object());
    if (controls.contains("models") && controls["models"].is_array())
        for (const auto& m : controls["models"]) {
            std::string terms;
            if (m.contains("free_terms"))
                for (const auto& t : m["free_terms"]) terms += (terms.empty() ? "" : ", ") + t.get<std::string>();
            rows.push_back({{jsonText(m, "id")}, {formatPercent(jsonNumber(m, "heldout_residual_gain_pct"), 1)}, {terms}});
        }
    doc.text(PageLayout::left, y - 5, "Controls: the base model with as many free base terms (a cause must beat its own)",
             TextSize::heading, 0.0, Font::SansBold);
    return doc.table(PageLayout::left, y - 8, {{"control", 22, 0}, {"held-out gain", 22, 1}, {"free base terms", 136, 0}},
                     rows.empty() ? std::vector<std::vector<Cell>>{{{"none"}, {"-"}, {"no pool of free base terms"}}} : rows,
                     3.8, TextSize::table);
}

}  // namespace

void drawDiagnosisChecksPage(PdfDocument& doc, const ReportContext& c) {
    const auto& in = c.inputs;
    const double top = drawPageFrame(
        doc, c, "Diagnosis: does the cause show its own physics?",
        "A candidate is named only if, besides lowering the held-out residual, it lowers it inside its own signature "
        "(channels, windows and band declared from its physics before any fit), no parameter that carries its effect "
        "sits at the bound opposite its neutral value (absorbing a base-model error), and it beats its control: the "
        "base model given as many free base terms.",
        {"diagnose/diagnosis.json", "diagnose/signature.csv", "diagnose/controls/"});
    if (!in.diagnosis) {
        drawNotRun(doc, {PageLayout::left, top - 70, PageLayout::right, top - 10}, "Diagnosis", in.diagnosisAbsence);
        return;
    }
    const json& d = *in.diagnosis;
    const std::string cause = jsonText(d.value("verdict", json::object()), "cause", "none");
    const double plotEnd = drawSignaturePlot(doc, c, d, top);
    const double tableEnd = drawCheckTable(doc, d, cause, plotEnd);
    drawControlTable(doc, d, tableEnd);
}

}  // namespace forkbench::report

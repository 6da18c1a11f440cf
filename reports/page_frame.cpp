#include "reports/report_pages.h"

#include <algorithm>
#include <cmath>

namespace forkbench::report {

using namespace plot;

double drawPageFrame(PdfDocument& doc, const ReportContext& c, const std::string& title, const std::string& caption,
                     const std::vector<std::string>& sources) {
    return drawPageFrame(doc,
                         c.inputs.manifest.vehicleName + " on " + c.inputs.manifest.testName + "  |  " + c.generator +
                             "  |  run " + c.inputs.manifest.createdUtc,
                         c.pageCount, title, caption, sources);
}

double drawPageFrame(PdfDocument& doc, const std::string& footerLine, int pageCount, const std::string& title,
                     const std::string& caption, const std::vector<std::string>& sources) {
    const double top = doc.height_mm();
    doc.text(PageLayout::left, top - 13, title, TextSize::pageTitle, 0.0, Font::SansBold);
    double y = doc.paragraph(PageLayout::left, top - 18, PageLayout::right - PageLayout::left, caption,
                             TextSize::body, Font::Sans, Colour::DarkGrey);
    doc.line(PageLayout::left, 17.5, PageLayout::right, 17.5, {Colour::Grey, 0.4, 1});
    std::string data;
    for (const auto& s : sources) data += (data.empty() ? "Data: " : ", ") + s;
    doc.text(PageLayout::left, 14.5, data, TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
    doc.text(PageLayout::left, 10.5, footerLine, TextSize::small, 0.0, Font::Sans, Colour::DarkGrey);
    doc.text(PageLayout::right, 10.5, "page " + std::to_string(doc.pageCount()) + " / " + std::to_string(pageCount),
             TextSize::body, 1.0, Font::Sans, Colour::DarkGrey);
    return y - 3.0;
}

void drawNotRun(PdfDocument& doc, const Box& box, const std::string& what, const std::string& reason) {
    doc.fill(box, Colour::NoteFill);
    doc.stroke(box, {Colour::Grey, 0.5, 1});
    const double cx = 0.5 * (box.left + box.right), cy = 0.5 * (box.bottom + box.top);
    doc.text(cx, cy + 4, what + ": not run", TextSize::pageTitle, 0.5, Font::SansBold, Colour::DarkGrey);
    doc.text(cx, cy - 3, reason, TextSize::body, 0.5, Font::Sans, Colour::DarkGrey);
}

std::vector<SimulatedSeries> listSimulations(const ReportContext& c) {
    std::vector<SimulatedSeries> out{
        {"simulation, before updating", Colour::Blue, &c.inputs.initial.channels, &c.analysis.initial}};
    if (c.inputs.calibrated && c.analysis.calibrated)
        out.push_back({"simulation, after updating", Colour::Red, &c.inputs.calibrated->channels,
                       &*c.analysis.calibrated});
    return out;
}

std::pair<double, double> findRange(const std::vector<const std::vector<double>*>& series, double pad) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto* s : series)
        for (double v : *s)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!std::isfinite(lo)) return {0.0, 1.0};
    if (hi <= lo) {
        const double d = std::max(1.0, std::abs(lo) * 0.1);
        return {lo - d, hi + d};
    }
    const double span = hi - lo;
    return {lo - pad * span, hi + pad * span};
}

}  // namespace forkbench::report

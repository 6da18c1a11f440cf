// Axes, legends and number formats of the plotting layer (pdf_plot.h).
#include "common/number_format.h"
#include "reports/pdf_plot.h"
#include "reports/pdf_plot_detail.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace forkbench::plot {

using namespace detail;

// ---------------------------------------------------------------------------------------------
// Axes

Axes::Axes(const PdfDocument& document, const Box& box, Axis x, Axis y, double textHeight)
    : document_(document), box_(box), x_(std::move(x)), y_(std::move(y)), textHeight_mm_(textHeight) {
    if (!(x_.max > x_.min)) x_.max = x_.min + 1.0;
    if (!(y_.max > y_.min)) y_.max = y_.min + 1.0;
    if (x_.log && !(x_.min > 0)) throw std::logic_error("Axes: a log x axis needs a positive minimum");
    if (y_.log && !(y_.min > 0)) throw std::logic_error("Axes: a log y axis needs a positive minimum");
}

double Axes::mapX(double x) const { return x_.log ? std::log10(std::max(x, x_.min)) : x; }
double Axes::mapY(double y) const { return y_.log ? std::log10(std::max(y, y_.min)) : y; }

void Axes::activate() const {
    plsvpa(box_.left, box_.right, box_.bottom, box_.top);
    plwind(mapX(x_.min), mapX(x_.max), mapY(y_.min), mapY(y_.max));
}

void Axes::drawFrame(const std::string& title, bool grid) {
    activate();
    plschr(textHeight_mm_, 1.0);
    selectFont(Font::Sans);
    const std::string xl = x_.log ? "l" : "", yl = y_.log ? "l" : "";
    const double xStep = x_.log ? 0.0 : findTickStep(x_.max - x_.min, std::max(2.0, box_.width() / 18.0));
    const double yStep = y_.log ? 0.0 : findTickStep(y_.max - y_.min, std::max(2.0, box_.height() / 11.0));
    if (grid) {
        selectPen({Colour::LightGrey, 0.35, 1});
        plbox(("g" + xl).c_str(), xStep, 0, ("g" + yl).c_str(), yStep, 0);
    }
    selectPen({Colour::Black, 0.6, 1});
    // An axis without numbers is a category axis: frame only, no ticks.
    plbox(((x_.numbers ? "bcnst" : "bc") + xl).c_str(), xStep, 0, ((y_.numbers ? "bcnstv" : "bc") + yl).c_str(), yStep,
          0);
    // Room for the widest tick label (PLplot reports its digit count; one more for a sign).
    PLINT digmax = 0, digits = 0;
    plgyax(&digmax, &digits);
    const bool negative = !y_.log && y_.min < 0;
    const double yLabelOffset = 1.3 + 0.83 * (std::max<PLINT>(digits, y_.log ? 3 : 1) + (negative ? 0.6 : 0.0));
    plcol0(index(Colour::Black));
    if (!x_.label.empty()) plmtex("b", 3.0, 0.5, 0.5, escape(x_.label).c_str());
    if (!y_.label.empty()) plmtex("l", yLabelOffset, 0.5, 0.5, escape(y_.label).c_str());
    title_ = title;
    if (!title.empty()) {
        selectFont(Font::SansBold);
        plmtex("t", 0.9, 0.0, 0.0, escape(title).c_str());
        selectFont(Font::Sans);
    }
}

void Axes::line(const std::vector<double>& x, const std::vector<double>& y, const Pen& pen) const {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 2) return;
    activate();
    selectPen(pen);
    // Only the visible span (x sorted: time and frequency axes), reduced to a min/max envelope
    // of a few buckets per mm so that long records stay small and every peak is kept.
    std::size_t begin = 0, end = n;
    const bool sorted = std::is_sorted(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
    if (sorted) {
        begin = static_cast<std::size_t>(std::lower_bound(x.begin(), x.begin() + n, x_.min) - x.begin());
        end = static_cast<std::size_t>(std::upper_bound(x.begin(), x.begin() + n, x_.max) - x.begin());
        begin = begin > 0 ? begin - 1 : 0;
        end = std::min(n, end + 1);
    }
    std::vector<PLFLT> px, py;
    auto flush = [&] {
        if (px.size() >= 2) plline(static_cast<PLINT>(px.size()), px.data(), py.data());
        px.clear();
        py.clear();
    };
    const std::size_t buckets = static_cast<std::size_t>(std::max(50.0, box_.width() * 6.0));
    const std::size_t count = end > begin ? end - begin : 0;
    if (sorted && count > 4 * buckets) {
        const double x0 = x[begin], span = x[end - 1] - x[begin];
        std::size_t k = begin;
        for (std::size_t b = 0; b < buckets && k < end; ++b) {
            const double limit = x0 + span * static_cast<double>(b + 1) / static_cast<double>(buckets);
            std::size_t iMin = k, iMax = k;
            bool any = false;
            for (; k < end && (x[k] <= limit || b + 1 == buckets); ++k) {
                if (!std::isfinite(y[k])) continue;
                if (!any || y[k] < y[iMin]) iMin = k;
                if (!any || y[k] > y[iMax]) iMax = k;
                any = true;
            }
            if (!any) {
                flush();
                continue;
            }
            for (std::size_t i : {std::min(iMin, iMax), std::max(iMin, iMax)}) {
                px.push_back(mapX(x[i]));
                py.push_back(mapY(y[i]));
            }
        }
    } else {
        for (std::size_t k = begin; k < end; ++k) {
            if (!std::isfinite(x[k]) || !std::isfinite(y[k])) {
                flush();
                continue;
            }
            px.push_back(mapX(x[k]));
            py.push_back(mapY(y[k]));
        }
    }
    flush();
    pllsty(1);
}

void Axes::bars(const std::vector<double>& edges, const std::vector<double>& heights, Colour fillColour,
                const Pen& outline) const {
    activate();
    const double base = mapY(y_.log ? y_.min : 0.0);
    for (std::size_t k = 0; k + 1 < edges.size() && k < heights.size(); ++k) {
        if (!(heights[k] > 0) && y_.log) continue;
        const std::array<PLFLT, 4> px{mapX(edges[k]), mapX(edges[k + 1]), mapX(edges[k + 1]), mapX(edges[k])};
        const std::array<PLFLT, 4> py{base, base, mapY(heights[k]), mapY(heights[k])};
        plcol0(index(fillColour));
        plfill(4, px.data(), py.data());
        selectPen(outline);
        const std::array<PLFLT, 5> lx{px[0], px[1], px[2], px[3], px[0]};
        const std::array<PLFLT, 5> ly{py[0], py[1], py[2], py[3], py[0]};
        plline(5, lx.data(), ly.data());
    }
}

void Axes::spanX(double x0, double x1, Colour fillColour) const {
    const double a = std::max(x0, x_.min), b = std::min(x1, x_.max);
    if (!(b > a)) return;
    activate();
    plcol0(index(fillColour));
    const std::array<PLFLT, 4> px{mapX(a), mapX(b), mapX(b), mapX(a)};
    const std::array<PLFLT, 4> py{mapY(y_.min), mapY(y_.min), mapY(y_.max), mapY(y_.max)};
    plfill(4, px.data(), py.data());
}

void Axes::vline(double x, const Pen& pen, const std::string& label) const {
    if (x < x_.min || x > x_.max) return;
    activate();
    selectPen(pen);
    const std::array<PLFLT, 2> px{mapX(x), mapX(x)};
    const std::array<PLFLT, 2> py{mapY(y_.min), mapY(y_.max)};
    plline(2, px.data(), py.data());
    pllsty(1);
    if (!label.empty()) {
        const double dx = 0.6 * (mapX(x_.max) - mapX(x_.min)) / box_.width();  // 0.6 mm
        const double top = mapY(y_.max) - 0.6 * textHeight_mm_ * (mapY(y_.max) - mapY(y_.min)) / box_.height();
        plschr(0.85 * textHeight_mm_, 1.0);
        selectFont(Font::Sans);
        plcol0(index(pen.colour));
        plptex(mapX(x) + dx, top, 1.0, 0.0, 0.0, escape(label).c_str());
    }
}

void Axes::hline(double y, const Pen& pen, const std::string& label) const {
    if (y < y_.min || y > y_.max) return;
    activate();
    selectPen(pen);
    const std::array<PLFLT, 2> px{mapX(x_.min), mapX(x_.max)};
    const std::array<PLFLT, 2> py{mapY(y), mapY(y)};
    plline(2, px.data(), py.data());
    pllsty(1);
    if (!label.empty()) {
        const double mm = (mapY(y_.max) - mapY(y_.min)) / box_.height();
        const bool nearTop = mapY(y_.max) - mapY(y) < 2.5 * textHeight_mm_ * mm;
        const double dy = (nearTop ? -1.0 : 0.9) * textHeight_mm_ * mm;
        const double dx = 1.0 * (mapX(x_.max) - mapX(x_.min)) / box_.width();
        plschr(0.85 * textHeight_mm_, 1.0);
        selectFont(Font::Sans);
        plcol0(index(pen.colour));
        plptex(mapX(x_.max) - dx, mapY(y) + dy, 1.0, 0.0, 1.0, escape(label).c_str());
    }
}

void Axes::marker(double x, double y, const std::string& glyph, Colour colour, double height) const {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    activate();
    plschr(height, 1.0);
    selectFont(Font::Sans);
    plcol0(index(colour));
    const PLFLT px = mapX(x), py = mapY(y);
    plstring(1, &px, &py, escape(glyph).c_str());
}

void Axes::text(double x, double y, const std::string& s, double height, double just, Colour colour,
                double angle) const {
    if (s.empty() || !std::isfinite(x) || !std::isfinite(y)) return;
    activate();
    plschr(height, 1.0);
    selectFont(Font::Sans);
    plcol0(index(colour));
    // plptex takes the direction in world units: scale the page direction by world units per mm.
    const double radians = angle * std::acos(-1.0) / 180.0;
    const double dx = std::cos(radians) * (mapX(x_.max) - mapX(x_.min)) / box_.width();
    const double dy = std::sin(radians) * (mapY(y_.max) - mapY(y_.min)) / box_.height();
    plptex(mapX(x), mapY(y), dx, dy, just, escape(s).c_str());
}

void Axes::legendRow(const std::vector<LegendEntry>& entries) const {
    const double h = 0.95 * textHeight_mm_, sample = 7.0, gap = 4.0;
    double width = 0;
    for (const auto& e : entries) width += sample + 1.5 + PdfDocument::estimateWidth(e.text, h) + gap;
    width -= gap;
    const double titleWidth = PdfDocument::estimateWidth(title_, textHeight_mm_, Font::SansBold);
    const bool clash = box_.left + titleWidth + 4.0 > box_.right - width;
    const double y = box_.top + 0.9 * textHeight_mm_ + 0.5 * textHeight_mm_ + (clash ? 1.7 * textHeight_mm_ : 0.0);
    double x = box_.right - width;
    for (const auto& e : entries) {
        switch (e.kind) {
        case LegendEntry::Kind::Line: document_.line(x, y, x + sample, y, {e.pen.colour, std::max(1.0, e.pen.width), e.pen.style}); break;
        case LegendEntry::Kind::Swatch: document_.fill({x, y - 0.4 * h, x + sample, y + 0.4 * h}, e.fill); break;
        case LegendEntry::Kind::Marker: document_.text(x + 0.5 * sample, y, e.glyph, h, 0.5, Font::Sans, e.pen.colour); break;
        }
        document_.text(x + sample + 1.5, y, e.text, h);
        x += sample + 1.5 + PdfDocument::estimateWidth(e.text, h) + gap;
    }
}

void Axes::legend(const std::vector<LegendEntry>& entries, LegendPlace place) const {
    if (entries.empty()) return;
    if (place == LegendPlace::AboveRow) {
        legendRow(entries);
        return;
    }
    activate();
    plschr(0.9 * textHeight_mm_, 1.0);
    selectFont(Font::Sans);
    const auto n = static_cast<PLINT>(entries.size());
    std::vector<PLINT> opts, textColours, boxColours, boxPatterns, lineColours, lineStyles, symbolColours,
        symbolNumbers;
    std::vector<PLFLT> boxScales, boxLineWidths, lineWidths, symbolScales;
    std::vector<std::string> texts, symbols;
    for (const auto& e : entries) {
        switch (e.kind) {
        case LegendEntry::Kind::Line: opts.push_back(PL_LEGEND_LINE); break;
        case LegendEntry::Kind::Swatch: opts.push_back(PL_LEGEND_COLOR_BOX); break;
        case LegendEntry::Kind::Marker: opts.push_back(PL_LEGEND_SYMBOL); break;
        }
        textColours.push_back(index(Colour::Black));
        texts.push_back(escape(e.text));
        boxColours.push_back(index(e.fill));
        boxPatterns.push_back(0);
        boxScales.push_back(0.9);
        boxLineWidths.push_back(1.0);
        lineColours.push_back(index(e.pen.colour));
        lineStyles.push_back(e.pen.style);
        lineWidths.push_back(std::max(1.0, e.pen.width));
        symbolColours.push_back(index(e.pen.colour));
        symbolScales.push_back(1.0);
        symbolNumbers.push_back(1);
        symbols.push_back(escape(e.glyph.empty() ? "●" : e.glyph));
    }
    std::vector<const char*> textPtr, symbolPtr;
    for (const auto& t : texts) textPtr.push_back(t.c_str());
    for (const auto& s : symbols) symbolPtr.push_back(s.c_str());
    PLINT position = 0, rows = n, columns = 1;
    PLFLT offsetX = 0.01, offsetY = 0.02;
    switch (place) {
    case LegendPlace::InsideTopRight: position = PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT; break;
    case LegendPlace::AboveRow: break;  // drawn by legendRow
    }
    const PLFLT sampleWidth = std::min(0.08, 9.0 / box_.width());  // about 9 mm of line
    PLFLT legendWidth = 0, legendHeight = 0;
    pllegend(&legendWidth, &legendHeight, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, offsetX, offsetY,
             sampleWidth, index(Colour::White), index(Colour::Grey), 1, rows, columns, n, opts.data(), 0.8, 1.0, 1.6,
             0.0, textColours.data(), textPtr.data(), boxColours.data(), boxPatterns.data(), boxScales.data(),
             boxLineWidths.data(), lineColours.data(), lineStyles.data(), lineWidths.data(), symbolColours.data(),
             symbolScales.data(), symbolNumbers.data(), symbolPtr.data());
    pllsty(1);
}

void Axes::image(const std::vector<std::vector<double>>& z, double x0, double x1, double y0, double y1, double zMin,
                 double zMax, const std::string& zLabel) const {
    if (z.empty() || z.front().empty()) return;
    if (!(zMax > zMin)) zMax = zMin + 1.0;
    activate();
    const auto nx = static_cast<PLINT>(z.size()), ny = static_cast<PLINT>(z.front().size());
    std::vector<std::vector<PLFLT>> clipped(z.size());
    std::vector<const PLFLT*> rows;
    for (std::size_t i = 0; i < z.size(); ++i) {
        clipped[i].resize(static_cast<std::size_t>(ny));
        for (std::size_t j = 0; j < clipped[i].size(); ++j) {
            const double v = j < z[i].size() ? z[i][j] : zMin;
            // plimage draws only values within [zMin, zMax]: NaN cells go below and stay blank.
            clipped[i][j] = std::isfinite(v) ? std::clamp(v, zMin, zMax) : zMin - (zMax - zMin);
        }
        rows.push_back(clipped[i].data());
    }
    plimage(rows.data(), nx, ny, x0, x1, y0, y1, zMin, zMax, std::max(x0, x_.min), std::min(x1, x_.max),
            std::max(y0, y_.min), std::min(y1, y_.max));
    plschr(0.85 * textHeight_mm_, 1.0);
    selectFont(Font::Sans);
    plcol0(index(Colour::Black));
    plwidth(0.5);
    const std::string label = escape(zLabel);
    const char* labels[] = {label.c_str()};
    PLINT labelOpts[] = {PL_COLORBAR_LABEL_TOP};
    const char* axisOpts[] = {"bcvtm"};
    PLFLT ticks[] = {0.0};
    PLINT subTicks[] = {0};
    PLINT valueCounts[] = {2};
    PLFLT range[] = {zMin, zMax};
    const PLFLT* values[] = {range};
    PLFLT barWidth = 0, barHeight = 0;
    plcolorbar(&barWidth, &barHeight, PL_COLORBAR_GRADIENT,
               PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.015, 0.0, 3.0 / box_.width(), 1.0,
               index(Colour::White), index(Colour::Black), 1, 0.0, 0.0, 0, 0.0, 1, labelOpts, labels, 1, axisOpts,
               ticks, subTicks, valueCounts, values);
}

// ---------------------------------------------------------------------------------------------
// Number formats

double findTickStep(double span, double count) {
    if (!(span > 0) || !(count > 0)) return 0.0;
    const double raw = span / count;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    double best = decade;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (std::abs(std::log(m * decade / raw)) < std::abs(std::log(best / raw))) best = m * decade;
    return best;
}

// The report's number texts are the common rules (common/number_format.h) with a "-" for a
// missing value; these add only what a page needs on top.

std::string formatFixed(double x, int decimals) {
    if (!std::isfinite(x)) return "-";
    std::string s = forkbench::formatFixed(x, decimals);
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // "-0.00"
    return s;
}

std::string formatPercent(double x, int decimals) {
    if (!std::isfinite(x)) return "-";
    const std::string s = forkbench::formatFixed(x, decimals);
    return (s[0] == '-' ? s : "+" + s) + "\u00a0%";  // always signed; no line break before the %
}

std::string formatSignificant(double x, int digits) {
    if (!std::isfinite(x)) return "-";
    const double a = std::abs(x);
    if (a != 0 && (a >= 1e3 || a < 1e-3)) {
        char text[64];
        std::snprintf(text, sizeof text, "%.*e", std::max(0, digits - 1), x);
        return text;
    }
    return forkbench::formatSignificant(x, digits);
}

}  // namespace forkbench::plot

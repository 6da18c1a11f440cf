#include "reports/pdf_plot.h"
#include "reports/pdf_plot_detail.h"

#include "common/errors.h"
#include "common/file_output.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace forkbench::plot {

using namespace detail;

namespace {

/// PLplot's plabort messages of the open document (PLplot's handler has no user data).
std::vector<std::string>& warnings() {
    static std::vector<std::string> list;
    return list;
}

void collectWarning(PLCHAR_VECTOR message) { warnings().emplace_back(message ? message : ""); }

struct Rgba {
    int r, g, b;
    double a;
};

// Indexed by Colour.
const std::array<Rgba, 18> kPalette{{
    {255, 255, 255, 1.0},  // White
    {0, 0, 0, 1.0},        // Black
    {165, 165, 165, 1.0},  // Grey
    {31, 100, 200, 1.0},   // Blue
    {214, 39, 40, 1.0},    // Red
    {44, 150, 44, 1.0},    // Green
    {230, 120, 0, 1.0},    // Orange
    {222, 222, 222, 1.0},  // LightGrey
    {90, 150, 230, 0.22},  // ShadeBlue
    {190, 235, 190, 1.0},  // PassFill
    {250, 195, 190, 1.0},  // FailFill
    {128, 60, 170, 1.0},   // Purple
    {140, 86, 60, 1.0},    // Brown
    {245, 150, 40, 0.25},  // ShadeOrange
    {95, 95, 95, 1.0},     // DarkGrey
    {0, 128, 128, 1.0},    // Teal
    {228, 232, 240, 1.0},  // HeaderFill
    {246, 243, 225, 1.0},  // NoteFill
}};

}  // namespace

namespace detail {

int index(Colour c) { return static_cast<int>(c); }

/// PLplot treats '#' as the escape of its text commands; "##" is a literal '#'.
std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        out.push_back(c);
        if (c == '#') out.push_back('#');
    }
    return out;
}

void selectFont(Font font) {
    switch (font) {
    case Font::Sans: plsfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_MEDIUM); break;
    case Font::SansBold: plsfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_BOLD); break;
    case Font::SansItalic: plsfont(PL_FCI_SANS, PL_FCI_ITALIC, PL_FCI_MEDIUM); break;
    case Font::Mono: plsfont(PL_FCI_MONO, PL_FCI_UPRIGHT, PL_FCI_MEDIUM); break;
    }
}

void selectPen(const Pen& pen) {
    plcol0(index(pen.colour));
    plwidth(pen.width);
    pllsty(pen.style);
}

}  // namespace detail

namespace {

/// Number of UTF-8 code points, for width estimates.
std::size_t countGlyphs(const std::string& s) {
    std::size_t n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) ++n;
    return n;
}

/// Advance of a glyph of the sans font relative to PLplot's character height: DejaVu Sans
/// advances (in em) times the em of the pdfcairo output, about 1.3 character heights
/// (measured on rendered pages). Bold is about 10 % wider; the mono font is 0.6 em a glyph.
double estimateAdvance(unsigned char c) {
    if (c >= 0x80) return 0.9;  // a UTF-8 lead byte: symbols and accented letters
    if (std::strchr("ilj.,:;'|!", c)) return 0.38;
    if (std::strchr("ftrI()[]-/ ", c)) return 0.52;
    if (std::strchr("mwMW%", c)) return 1.2;
    if (c == '_') return 0.65;
    if (std::isdigit(c)) return 0.83;
    if (std::islower(c)) return 0.78;
    if (std::isupper(c)) return 0.92;
    return 0.8;
}

constexpr double kMonoAdvance = 0.78;
constexpr double kBoldFactor = 1.1;

/// The first `count` code points of a UTF-8 string.
std::string takeGlyphs(const std::string& s, std::size_t count) {
    std::size_t n = 0, k = 0;
    for (; k < s.size(); ++k)
        if ((static_cast<unsigned char>(s[k]) & 0xC0) != 0x80 && n++ == count) break;
    return s.substr(0, k);
}


}  // namespace

// ---------------------------------------------------------------------------------------------
// PdfDocument

PdfDocument::PdfDocument(const std::string& path) : path_(path), tmpPath_(path + ".tmp") {
    const std::filesystem::path target(path);
    if (target.has_parent_path()) makeDirectories(target.parent_path().string());
    warnings().clear();
    PLINT previous = 0, stream = 0;
    plgstrm(&previous);
    plmkstrm(&stream);
    previousStream_ = previous;
    stream_ = stream;
    plsdev("pdfcairo");
    plsfnam(tmpPath_.c_str());
    plspage(0, 0, 595, 842, 0, 0);  // A4 portrait in points
    plscmap0n(static_cast<PLINT>(kPalette.size()));
    for (std::size_t i = 0; i < kPalette.size(); ++i)
        plscol0a(static_cast<PLINT>(i), kPalette[i].r, kPalette[i].g, kPalette[i].b, kPalette[i].a);
    // cmap1 for colour maps: dark blue - teal - green - yellow (perceptually ordered, prints in grey).
    const std::array<PLFLT, 5> pos{0.0, 0.3, 0.55, 0.8, 1.0};
    const std::array<PLFLT, 5> r{0.19, 0.16, 0.20, 0.60, 0.99};
    const std::array<PLFLT, 5> g{0.05, 0.35, 0.60, 0.80, 0.91};
    const std::array<PLFLT, 5> b{0.33, 0.55, 0.53, 0.28, 0.15};
    plscmap1n(256);
    plscmap1l(1, static_cast<PLINT>(pos.size()), pos.data(), r.data(), g.data(), b.data(), nullptr);
    plsabort(collectWarning);
    plinit();
    open_ = true;
}

PdfDocument::~PdfDocument() {
    if (!open_) return;
    plsstrm(stream_);
    plend1();
    plsstrm(previousStream_);
    plsabort(nullptr);
    std::error_code ec;
    std::filesystem::remove(tmpPath_, ec);
}

void PdfDocument::beginPage() {
    checkWarnings(pages_ == 0 ? "before page 1" : "on page " + std::to_string(pages_));
    pladv(0);
    ++pages_;
    PLFLT xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    plgspa(&xmin, &xmax, &ymin, &ymax);
    width_mm_ = xmax - xmin;
    height_mm_ = ymax - ymin;
}

void PdfDocument::usePageCoordinates() const {
    plsvpa(0, width_mm_, 0, height_mm_);
    plwind(0, width_mm_, 0, height_mm_);
}

void PdfDocument::text(double x, double y, const std::string& s, double height, double just, Font font,
                       Colour colour) const {
    if (s.empty()) return;
    usePageCoordinates();
    plschr(height, 1.0);
    selectFont(font);
    plcol0(index(colour));
    plptex(x, y, 1.0, 0.0, just, escape(s).c_str());
}

double PdfDocument::estimateWidth(const std::string& s, double height, Font font) {
    if (font == Font::Mono) return kMonoAdvance * height * static_cast<double>(countGlyphs(s));
    double w = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) w += estimateAdvance(c);
    return w * height * (font == Font::SansBold ? kBoldFactor : 1.0);
}

std::vector<std::string> PdfDocument::wrapText(double width, const std::string& s, double height, Font font) {
    std::istringstream words(s);
    std::string word, line;
    std::vector<std::string> lines;
    while (words >> word) {
        if (!line.empty() && estimateWidth(line + " " + word, height, font) > width) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

double PdfDocument::paragraph(double x, double yTop, double width, const std::string& s, double height, Font font,
                              Colour colour) const {
    double y = yTop - 0.5 * height;
    for (const auto& line : wrapText(width, s, height, font)) {
        text(x, y, line, height, 0.0, font, colour);
        y -= kLineSpacing * height;
    }
    return y + 0.5 * height;
}

void PdfDocument::fill(const Box& box, Colour colour) const {
    usePageCoordinates();
    plcol0(index(colour));
    const std::array<PLFLT, 4> x{box.left, box.right, box.right, box.left};
    const std::array<PLFLT, 4> y{box.bottom, box.bottom, box.top, box.top};
    plfill(4, x.data(), y.data());
}

void PdfDocument::stroke(const Box& box, const Pen& pen) const {
    usePageCoordinates();
    selectPen(pen);
    const std::array<PLFLT, 5> x{box.left, box.right, box.right, box.left, box.left};
    const std::array<PLFLT, 5> y{box.bottom, box.bottom, box.top, box.top, box.bottom};
    plline(5, x.data(), y.data());
    pllsty(1);
}

void PdfDocument::line(double x0, double y0, double x1, double y1, const Pen& pen) const {
    usePageCoordinates();
    selectPen(pen);
    const std::array<PLFLT, 2> x{x0, x1}, y{y0, y1};
    plline(2, x.data(), y.data());
    pllsty(1);
}

double PdfDocument::table(double left, double top, const std::vector<TableColumn>& columns,
                          const std::vector<std::vector<Cell>>& rows, double rowHeight, double textHeight) const {
    double width = 0;
    for (const auto& c : columns) width += c.width_mm;
    const double pad = 1.2;
    auto drawRow = [&](double rowTop, const std::vector<Cell>& cells, bool header) {
        double x = left;
        for (std::size_t k = 0; k < columns.size(); ++k) {
            const Cell cell = k < cells.size() ? cells[k] : Cell{};
            const Colour fillColour = header ? Colour::HeaderFill : cell.fill;
            if (fillColour != Colour::White) fill({x, rowTop - rowHeight, x + columns[k].width_mm, rowTop}, fillColour);
            const double just = columns[k].just;
            const double tx = x + pad + just * (columns[k].width_mm - 2 * pad);
            // Text longer than its column is cut with an ellipsis rather than running into the next.
            const Font font = header ? Font::SansBold : cell.font;
            const double room = 0.95 * (columns[k].width_mm - 2 * pad);
            std::string shown = cell.text;
            if (estimateWidth(shown, textHeight, font) > room) {
                std::size_t n = countGlyphs(shown);
                while (n > 1 && estimateWidth(takeGlyphs(cell.text, n - 1) + "…", textHeight, font) > room) --n;
                shown = takeGlyphs(cell.text, n - 1) + "…";
            }
            text(tx, rowTop - 0.5 * rowHeight, shown, textHeight, just, font, cell.colour);
            x += columns[k].width_mm;
        }
    };
    std::vector<Cell> headerCells;
    for (const auto& c : columns) headerCells.push_back({c.header});
    drawRow(top, headerCells, true);
    double y = top - rowHeight;
    const Pen rule{Colour::Grey, 0.3, 1};
    line(left, top, left + width, top, {Colour::DarkGrey, 0.6, 1});
    line(left, y, left + width, y, {Colour::DarkGrey, 0.6, 1});
    for (const auto& r : rows) {
        drawRow(y, r, false);
        y -= rowHeight;
        line(left, y, left + width, y, rule);
    }
    line(left, y, left + width, y, {Colour::DarkGrey, 0.6, 1});
    return y;
}

void PdfDocument::checkWarnings(const std::string& where) const {
    if (warnings().empty()) return;
    std::string all;
    for (const auto& w : warnings()) all += (all.empty() ? "" : "; ") + w;
    warnings().clear();
    throw std::runtime_error(path_ + ": PLplot could not draw " + where + ": " + all);
}

void PdfDocument::finish() {
    checkWarnings("page " + std::to_string(pages_));
    plsstrm(stream_);
    plend1();
    plsstrm(previousStream_);
    plsabort(nullptr);
    open_ = false;
    replaceFileDurably(tmpPath_, path_);
}

}  // namespace forkbench::plot

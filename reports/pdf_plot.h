#pragma once
/// A small plotting layer over PLplot and its cairo PDF driver (pdfcairo): a multi-page A4
/// portrait vector PDF whose text stays text (pdftotext reads it), page coordinates in mm,
/// and axes with labelled units, legends, shaded spans, markers, bars and colour maps.
///
/// PLplot keeps global state: one PdfDocument at a time, on the calling thread. PLplot's
/// warnings (plabort) are collected and turned into an exception by `finish()`, so a page
/// that PLplot could not draw fails the report instead of passing silently. PLplot text
/// treats '#' as its escape character; every string passed here is escaped first.
#include <string>
#include <vector>

namespace forkbench::plot {

/// The report's colour set (PLplot cmap0 indices; index 0 is the white background).
enum class Colour {
    White = 0,
    Black,
    Grey,         ///< single measured runs
    Blue,         ///< simulation before updating
    Red,          ///< simulation after updating
    Green,
    Orange,
    LightGrey,    ///< grid
    ShadeBlue,    ///< translucent span (measured free fall)
    PassFill,     ///< table cell: within tolerance
    FailFill,     ///< table cell: outside tolerance
    Purple,
    Brown,
    ShadeOrange,  ///< translucent span (simulated lift-off / free fall)
    DarkGrey,     ///< secondary text
    Teal,
    HeaderFill,   ///< table header
    NoteFill,     ///< "not run" boxes
};

enum class Font { Sans, SansBold, SansItalic, Mono };

/// Text heights in mm (PLplot's character height: about the height of a capital; the font's
/// em is about 1.4 times larger, so 2.3 mm sets about 9 pt body text).
struct TextSize {
    static constexpr double title = 6.5;
    static constexpr double pageTitle = 4.3;
    static constexpr double heading = 2.9;
    static constexpr double body = 2.3;
    static constexpr double table = 2.05;
    static constexpr double small = 1.85;
    static constexpr double mono = 1.65;
    static constexpr double tick = 2.05;
};

/// A rectangle on the page, mm from the page's bottom-left corner.
struct Box {
    double left = 0, bottom = 0, right = 0, top = 0;
    double width() const { return right - left; }
    double height() const { return top - bottom; }
};

/// Line colour, width (pt) and PLplot line style (1 solid, 2 short dash, 3 long dash, ...).
struct Pen {
    Colour colour = Colour::Black;
    double width = 0.8;
    int style = 1;
};

struct Axis {
    double min = 0, max = 1;
    std::string label;   ///< with the unit in brackets
    bool log = false;    ///< decades; data <= 0 are drawn at the axis minimum
    bool numbers = true; ///< numeric tick labels (off for category axes)
};

/// One legend line: a line sample, a filled swatch or a marker glyph.
struct LegendEntry {
    enum class Kind { Line, Swatch, Marker };
    Kind kind = Kind::Line;
    std::string text;
    Pen pen;
    Colour fill = Colour::White;
    std::string glyph;   ///< for markers, e.g. "●"

    static LegendEntry line(std::string text, Pen pen) { return {Kind::Line, std::move(text), pen, Colour::White, ""}; }
    static LegendEntry swatch(std::string text, Colour fill) { return {Kind::Swatch, std::move(text), {}, fill, ""}; }
    static LegendEntry marker(std::string text, Colour colour, std::string glyph) {
        return {Kind::Marker, std::move(text), {colour, 1.0, 1}, Colour::White, std::move(glyph)};
    }
};

/// Where a legend goes: inside the axes at a corner (PLplot's pllegend, boxed), or as one row
/// above the frame, right-aligned, moved up a line when it would meet the title.
enum class LegendPlace { InsideTopRight, AboveRow };

/// A table cell's text and background.
struct Cell {
    std::string text;
    Colour fill = Colour::White;
    Font font = Font::Sans;
    Colour colour = Colour::Black;
};

struct TableColumn {
    std::string header;
    double width_mm = 20;
    double just = 0;   ///< 0 left, 0.5 centre, 1 right
};

class PdfDocument {
public:
    /// Opens a pdfcairo stream on A4 portrait (595 x 842 pt) writing to "<path>.tmp".
    /// @throws InputError naming the path if its folder cannot be created.
    explicit PdfDocument(const std::string& path);
    ~PdfDocument();
    PdfDocument(const PdfDocument&) = delete;
    PdfDocument& operator=(const PdfDocument&) = delete;

    /// Starts a new page (the first call starts page 1).
    void beginPage();
    int pageCount() const { return pages_; }
    double width_mm() const { return width_mm_; }
    double height_mm() const { return height_mm_; }

    /// Text at (x, y) mm: `just` 0 left-aligned at x, 0.5 centred, 1 right-aligned;
    /// y is the text's vertical centre.
    void text(double x_mm, double y_mm, const std::string& text, double height_mm, double just = 0.0,
              Font font = Font::Sans, Colour colour = Colour::Black) const;
    /// Text wrapped into lines of at most `width_mm` (approximate glyph widths); returns the
    /// y of the line after the last one.
    double paragraph(double x_mm, double yTop_mm, double width_mm, const std::string& text, double height_mm,
                     Font font = Font::Sans, Colour colour = Colour::Black) const;
    /// Estimated width of a text line.
    static double estimateWidth(const std::string& text, double height_mm, Font font = Font::Sans);
    /// The lines `paragraph` would draw.
    static std::vector<std::string> wrapText(double width_mm, const std::string& text, double height_mm,
                                             Font font = Font::Sans);
    /// Line pitch of `paragraph` as a multiple of the text height.
    static constexpr double kLineSpacing = 1.55;
    void fill(const Box& box, Colour colour) const;
    void stroke(const Box& box, const Pen& pen) const;
    void line(double x0_mm, double y0_mm, double x1_mm, double y1_mm, const Pen& pen) const;
    /// A table with a header row; returns the y (mm) of its bottom edge.
    double table(double left_mm, double top_mm, const std::vector<TableColumn>& columns,
                 const std::vector<std::vector<Cell>>& rows, double rowHeight_mm, double textHeight_mm) const;

    /// Ends the stream and moves the PDF into place (write-and-rename).
    /// @throws std::runtime_error quoting PLplot's warnings if it reported any.
    void finish();

private:
    void usePageCoordinates() const;
    void checkWarnings(const std::string& where) const;

    std::string path_, tmpPath_;
    int stream_ = -1, previousStream_ = -1;
    int pages_ = 0;
    double width_mm_ = 0, height_mm_ = 0;
    bool open_ = false;
};

/// A plot area on the current page. Each drawing call re-selects this viewport, so several
/// axes on one page can be drawn in any order.
class Axes {
public:
    /// `box` is the data area; ticks, labels and title go outside it.
    Axes(const PdfDocument& document, const Box& box, Axis x, Axis y, double textHeight_mm = TextSize::tick);

    /// Light grid (unless `grid` is false), frame, ticks, tick labels, axis labels and a title
    /// above the frame. Linear axes get about one major tick per 18 mm (x) or 9 mm (y), at
    /// 1, 2 or 5 times a power of ten.
    void drawFrame(const std::string& title = "", bool grid = true);
    void line(const std::vector<double>& x, const std::vector<double>& y, const Pen& pen) const;
    /// Bars from 0 (or the axis minimum on a log axis) between consecutive edges.
    void bars(const std::vector<double>& edges, const std::vector<double>& heights, Colour fill,
              const Pen& outline) const;
    /// A vertical band over the full height between x0 and x1.
    void spanX(double x0, double x1, Colour fill) const;
    /// A vertical line with an optional label at the top inside the frame.
    void vline(double x, const Pen& pen, const std::string& label = "") const;
    /// A horizontal line with an optional label just above it at the right end.
    void hline(double y, const Pen& pen, const std::string& label = "") const;
    void marker(double x, double y, const std::string& glyph, Colour colour, double height_mm = 3.0) const;
    /// Text at world (x, y), clipped to nothing; `just` as PdfDocument::text.
    void text(double x, double y, const std::string& text, double height_mm, double just = 0.0,
              Colour colour = Colour::Black, double angle_deg = 0.0) const;
    void legend(const std::vector<LegendEntry>& entries, LegendPlace place) const;
    /// A colour map of z[ix][iy] over [x0, x1] x [y0, y1] (cell edges), cmap1 from zMin to zMax,
    /// with a colour bar labelled `zLabel` to the right of the frame. Finite values are clamped
    /// to [zMin, zMax]; NaN cells are left blank.
    void image(const std::vector<std::vector<double>>& z, double x0, double x1, double y0, double y1,
               double zMin, double zMax, const std::string& zLabel) const;

    double mapX(double x) const;
    double mapY(double y) const;
    /// World units per mm of a linear y axis.
    double perMillimetreY() const { return (y_.max - y_.min) / box_.height(); }

private:
    void activate() const;
    void legendRow(const std::vector<LegendEntry>& entries) const;

    const PdfDocument& document_;
    Box box_;
    Axis x_, y_;
    double textHeight_mm_;
    std::string title_;
};

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` steps over `span`.
double findTickStep(double span, double count);

/// `x` with `decimals` digits after the point ("%.*f"), "-" for NaN; never "-0".
std::string formatFixed(double x, int decimals);
/// A signed percentage, "+9.86 %" (a no-break space before the %).
std::string formatPercent(double x, int decimals = 1);
/// x with `digits` significant digits: "7.80e+07" from 1000 up and below 0.001, else "0.512", "41".
std::string formatSignificant(double x, int digits = 3);

/// Writes a PDF of one page per function of `pages`, each called with the document and
/// `context` on a fresh page; returns the page count.
template <class Context, class Pages>
int drawDocument(const std::string& pdfPath, const Pages& pages, const Context& context) {
    PdfDocument document(pdfPath);
    for (const auto page : pages) {
        document.beginPage();
        page(document, context);
    }
    document.finish();
    return document.pageCount();
}

}  // namespace forkbench::plot

#pragma once
/// The pages of the test report, one function each, drawn on the current PdfDocument page.
/// Every page has a header (title and a one-paragraph caption saying what to look for) and
/// a footer naming the files its figures come from, so a reader can re-plot any of them.
#include "reports/pdf_plot.h"
#include "reports/report_analysis.h"
#include "reports/report_inputs.h"
#include "reports/report_series.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench::report {

struct ReportContext {
    const ReportInputs& inputs;
    const ReportAnalysis& analysis;
    const ReportSeries& series;
    std::string generator;     ///< "forkbench 0.1.0 (revision)" of the program writing the report
    std::string generatedUtc;
    int pageCount = 0;
};

/// Page layout in mm (A4 portrait, 210 x 297).
struct PageLayout {
    static constexpr double left = 16, right = 196;          ///< text column
    static constexpr double plotLeft = 30, plotRight = 194;  ///< data area of full-width plots
    static constexpr double contentTop = 262;                ///< below title and caption
    static constexpr double contentBottom = 22;              ///< above the footer
};

/// Title, caption and footer; returns the y (mm) below the caption where content starts.
double drawPageFrame(plot::PdfDocument& doc, const ReportContext& context, const std::string& title,
                     const std::string& caption, const std::vector<std::string>& sources);
/// The same frame for any report: `footerLine` says what was run and by whom, `pageCount`
/// the pages of the whole document.
double drawPageFrame(plot::PdfDocument& doc, const std::string& footerLine, int pageCount, const std::string& title,
                     const std::string& caption, const std::vector<std::string>& sources);
/// A shaded box saying a step was not run and why.
void drawNotRun(plot::PdfDocument& doc, const plot::Box& box, const std::string& what, const std::string& reason);

/// The simulations shown against the measurement: label, colour and channels.
struct SimulatedSeries {
    std::string label;
    plot::Colour colour;
    const TimeHistory* channels;
    const ReportFeatures* features;
};
std::vector<SimulatedSeries> listSimulations(const ReportContext& context);

/// Lower and upper limits of the finite values of several series, padded by `pad` of the span.
std::pair<double, double> findRange(const std::vector<const std::vector<double>*>& series, double pad = 0.05);

/// One curve of a load panel: a channel of a loads.csv times `scale` (kN from the CSV's N
/// by default; 1e-6 draws pascals in MPa, 1 draws metres as they are).
struct LoadCurve {
    const TimeHistory* loads;
    std::string channel;
    std::string label;
    plot::Pen pen;
    double scale = 1e-3;
};
/// The curves whose channel is present, on one axes over [begin, end] (the y range fits the
/// samples in that span), labelled in a legend row above; a "not run" box naming what is
/// missing when none is. The loads page and the calibration page share it, so every load
/// history of the report is drawn alike. Returns the axes for further marks, if drawn.
std::optional<plot::Axes> drawLoadPanel(plot::PdfDocument& doc, const plot::Box& box,
                                        const std::vector<LoadCurve>& curves, const std::string& title,
                                        const std::string& yLabel, double begin_s, double end_s);

void drawTitlePage(plot::PdfDocument& doc, const ReportContext& context);
void drawFlAzPage(plot::PdfDocument& doc, const ReportContext& context);
void drawChannelsPage(plot::PdfDocument& doc, const ReportContext& context);
void drawSpectraPage(plot::PdfDocument& doc, const ReportContext& context);
void drawModesPage(plot::PdfDocument& doc, const ReportContext& context);
void drawLoadsPage(plot::PdfDocument& doc, const ReportContext& context);
void drawDurabilityPage(plot::PdfDocument& doc, const ReportContext& context);
/// Calibration, first page: the verdict on held-out data, the targets, the records before and
/// after, the FL hub force before and after.
void drawCalibrationPage(plot::PdfDocument& doc, const ReportContext& context);
/// Calibration, second page: the parameters with their 95 % intervals, the objective history.
void drawCalibrationParametersPage(plot::PdfDocument& doc, const ReportContext& context);
void drawDiagnosisPage(plot::PdfDocument& doc, const ReportContext& context);
/// Diagnosis, second page: the signature before and after, the checks, the controls.
void drawDiagnosisChecksPage(plot::PdfDocument& doc, const ReportContext& context);

}  // namespace forkbench::report

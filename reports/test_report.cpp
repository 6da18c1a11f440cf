#include "reports/test_report.h"

#include "reports/pdf_plot.h"
#include "reports/report_analysis.h"
#include "reports/report_inputs.h"
#include "reports/report_pages.h"
#include "reports/report_series.h"
#include "reports/run_manifest.h"

#include "common/output_folder.h"

#include <filesystem>

namespace forkbench {

namespace fs = std::filesystem;

ReportResult writeTestReport(const std::string& runFolder, const std::string& pdfPath, const ReportOptions& options) {
    const ReportInputs inputs = readReportInputs(runFolder);
    const ReportAnalysis analysis = analyseReport(inputs);
    const ReportSeries series = calcReportSeries(inputs, analysis);

    ReportResult result;
    result.pdf = pdfPath;
    const std::filesystem::path pdf(pdfPath);
    const std::string stem = pdf.stem().string();
    result.dataFolder = (pdf.parent_path() / (stem == "report" ? "report_data" : stem + "_data")).string();
    // bandpass_hubs.csv is written only when the measured pitch was identified: an earlier
    // report's must not stay beside this one.
    removeEarlierResults(pdf.parent_path().string(), {pdf.filename().string(), fs::path(result.dataFolder).filename().string()});
    writeReportData(result.dataFolder, analysis, series);

    const report::ReportContext context{inputs, analysis, series, options.generator, formatUtcNow(),
                                        kReportPageCount};
    using PageFunction = void (*)(plot::PdfDocument&, const report::ReportContext&);
    const PageFunction pages[kReportPageCount] = {
        report::drawTitlePage,   report::drawFlAzPage,       report::drawChannelsPage,
        report::drawSpectraPage, report::drawModesPage,      report::drawLoadsPage,
        report::drawDurabilityPage, report::drawCalibrationPage, report::drawCalibrationParametersPage,
        report::drawDiagnosisPage, report::drawDiagnosisChecksPage};
    result.pages = plot::drawDocument(pdfPath, pages, context);
    result.verdict = analysis.verdict;
    return result;
}

}  // namespace forkbench

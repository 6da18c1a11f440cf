#include "reports/load_case_report.h"

#include "reports/load_case_pages.h"
#include "reports/run_manifest.h"

#include "common/file_output.h"
#include "common/output_folder.h"

#include <filesystem>

namespace forkbench {

namespace fs = std::filesystem;

ReportResult writeLoadCaseReport(const std::string& simulateFolder, const std::string& pdfPath,
                                 const ReportOptions& options) {
    const LoadCaseInputs inputs = readLoadCaseInputs(simulateFolder);
    const DurabilitySettings settings;  // `forkbench loads`' defaults
    const std::vector<LoadChannelFigures> figures =
        calcLoadChannelFigures(*inputs.run.loads, report::listDurabilityChannels(inputs), settings);
    const std::vector<LoadCaseCheck> checks = checkLoadCase(inputs);

    ReportResult result;
    result.pdf = pdfPath;
    const fs::path pdf(pdfPath);
    const std::string stem = pdf.stem().string();
    result.dataFolder = (pdf.parent_path() / (stem == "report" ? "report_data" : stem + "_data")).string();
    removeEarlierResults(pdf.parent_path().string(), {pdf.filename().string(), fs::path(result.dataFolder).filename().string()});
    writeFileAtomically((fs::path(result.dataFolder) / "load_case_durability.csv").string(),
                        formatLoadChannelFiguresCsv(figures, settings));

    using Page = void (*)(plot::PdfDocument&, const report::LoadCaseContext&);
    std::vector<Page> pages{report::drawLoadCaseTitlePage, report::drawLoadCaseWheelsPage};
    if (inputs.names.lift) pages.push_back(report::drawLoadCaseLiftPage);
    if (report::hasMastPages(inputs)) pages.push_back(report::drawLoadCaseMastPage);
    pages.push_back(report::drawLoadCaseDurabilityPage);

    const report::LoadCaseContext context{inputs,
                                          figures,
                                          settings,
                                          checks,
                                          summariseLoadCase(inputs),
                                          options.generator,
                                          formatUtcNow(),
                                          static_cast<int>(pages.size())};
    result.pages = plot::drawDocument(pdfPath, pages, context);
    result.verdict = context.summary + (allChecksPass(checks) ? "" : " A check against physics failed: see page 1.");
    return result;
}

}  // namespace forkbench

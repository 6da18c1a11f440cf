#pragma once
/// `forkbench report`: the PDF test report of a run folder and the CSV bundle of what it
/// plots beyond the step files (report_data/ beside the PDF).
///
/// Pages, always in this order (a step that did not run keeps its page, marked "not run"):
///  1 title: vehicle, test, dataset, dates, versions, inputs with SHA-256, verdict
///  2 FL_az: measured runs, average, simulation(s), pk1/pk2 with errors, free fall
///  3 every channel, measured vs simulated
///  4 PSD with the modes, spectrogram
///  5 band-passed hubs (mode phase) and the mode table
///  6 FL hub |F| with the static level and 4x line; chassis interface loads
///  7 rainflow histogram, range-mean matrix, DEL table
///  8 calibration: verdict on held-out data, targets, records before/after, FL hub force
///  9 calibration: parameters with their 95 % intervals, objective history
/// 10 diagnosis: symptoms, ranked candidates, cause, residual, extended parameters
/// 11 diagnosis checks: the signature before and after, absorbing, the controls
#include <string>

namespace forkbench {

constexpr int kReportPageCount = 11;

struct ReportOptions {
    /// Who writes the report, printed in every footer: "forkbench <version> (<git revision>)".
    std::string generator = "forkbench";
};

struct ReportResult {
    std::string pdf;
    std::string dataFolder;   ///< report_data/ (or <stem>_data/) beside the PDF
    int pages = 0;
    std::string verdict;
};

/// Reads the run folder, writes the PDF (write-and-rename) and its data bundle.
/// @throws InputError naming a missing or malformed file of the run folder.
ReportResult writeTestReport(const std::string& runFolder, const std::string& pdfPath,
                             const ReportOptions& options = {});

}  // namespace forkbench

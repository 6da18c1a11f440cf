#include "app/commands.h"
#include "common/errors.h"
#include "common/output_folder.h"
#include "reports/load_case_inputs.h"
#include "reports/load_case_report.h"
#include "reports/test_report.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include "forkbench_revision.h"

namespace forkbench::app {

namespace {
struct ReportArgs {
    std::string from, out = "forkbench-out/report/report.pdf";
};

int runReport(const ReportArgs& a) {
    if (a.out.size() < 5 || a.out.compare(a.out.size() - 4, 4, ".pdf") != 0)
        throw InputError("--out: \"" + a.out + "\" must name a .pdf file");
    ReportOptions options;
    options.generator = "forkbench " FORKBENCH_VERSION " (" FORKBENCH_GIT_REVISION ")";
    // The PDF's folder is its --out folder (a run's report lives in the run folder, which
    // `run` holds while it writes its report itself).
    const std::string folder = std::filesystem::path(a.out).parent_path().string();
    const OutputFolderLock lock(folder.empty() ? "." : folder, "report");
    std::cerr << "report: reading " << a.from << "\n";
    // A run folder (run.json) gets the test report against its measurement; a simulate
    // folder of any test kind gets the load-case report.
    const ReportResult r = isSimulateFolder(a.from) ? writeLoadCaseReport(a.from, a.out, options)
                                                    : writeTestReport(a.from, a.out, options);
    std::cout << "report: " << r.pages << " pages -> " << r.pdf << " (data: " << r.dataFolder << "): " << r.verdict
              << "\n";
    return 0;
}
}  // namespace

void addReportCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = root.add_subcommand(
        "report",
        "PDF test report of a run folder (A4, vector): title page with the verdict and the SHA-256 of every input; "
        "FL_az runs, average and simulation with pk1/pk2; every channel; PSD and spectrogram; band-passed hub "
        "phases and the mode table; FL hub force and chassis loads; rainflow and DEL; calibration; diagnosis. "
        "Steps absent from the run folder are marked \"not run\". The vehicle and dataset are found through "
        "run.json. Beside the PDF, <stem>_data/ (report_data/ for report.pdf) holds features.csv, psd_FL_az.csv, "
        "spectrogram_FL_az.csv and bandpass_hubs.csv. Given a simulate folder of any test kind instead (summary.json and "
        "loads.csv, no run.json), it writes the load-case report: the summary with its checks against physics, the "
        "hub and chassis loads, the mast's lift, cylinders, chains, stops and rollers when the run has them, and a "
        "durability table (extremes, rainflow, DEL), with <stem>_data/load_case_durability.csv.");
    cmd->add_option("--from", args->from, "run folder written by `forkbench run`, or a `forkbench simulate` folder")->required();
    cmd->add_option("--out", args->out, "PDF file to write")->capture_default_str();
    cmd->callback([args, &action] { action = [args] { return runReport(*args); }; });
}

}  // namespace forkbench::app

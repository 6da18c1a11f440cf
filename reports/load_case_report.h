#pragma once
/// `forkbench report --from SIMULATE_FOLDER`: the PDF report of one simulated load case of
/// any kind (bump, braking, lift_cycle), for the tests no rig has driven yet: what was run,
/// the checks against physics, the key figures, the hub and chassis loads, the mast's lift,
/// cylinders, chains, stops and rollers when the run has them, and the durability table.
///
/// Pages: 1 title (summary, checks, key figures, statics); 2 wheel loads (and the braking
/// run's speed and deceleration); 3-4 the mast's lift and its interface, tilt cylinders and
/// rollers, when loads.csv has them; last, durability. Beside the PDF, <stem>_data/ holds
/// load_case_durability.csv.
#include "reports/test_report.h"

#include <string>

namespace forkbench {

/// Reads the simulate folder, writes the PDF (write-and-rename) and its data bundle.
/// @throws InputError naming a missing or malformed file of the folder.
ReportResult writeLoadCaseReport(const std::string& simulateFolder, const std::string& pdfPath,
                                 const ReportOptions& options = {});

}  // namespace forkbench

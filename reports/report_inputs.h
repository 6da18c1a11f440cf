#pragma once
/// Everything a test report shows, read from a run folder (docs/interface.md): run.json, the
/// vehicle and measured dataset it names, and the step folders. simulate/ is required; the
/// other steps are optional and their pages say "not run" when their files are absent.
///
/// | folder               | files read                                           |
/// |----------------------|------------------------------------------------------|
/// | simulate/            | channels.csv, loads.csv, summary.json                |
/// | simulate-calibrated/ | channels.csv, summary.json, loads.csv if present (the calibrated vehicle) |
/// | loads/               | rainflow.csv, del.csv, range_mean.csv                |
/// | calibrate/           | calibration.json (or calibration.infeasible.json), history.csv |
/// | diagnose/            | diagnosis.json                                       |
#include "bench/vehicle_spec.h"
#include "measurement/measured_dataset.h"
#include "loads/time_history.h"
#include "reports/run_manifest.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// A CSV read as text: a header and rows of cells (history.csv has no fixed columns).
struct CsvTable {
    std::string file;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    /// Column index of `name`, or -1.
    int findColumn(const std::string& name) const;
    /// The cell as a number. @throws InputError naming file, line and column.
    double number(std::size_t row, std::size_t column) const;
};

/// Reads a comma-separated file with a header line. @throws InputError naming the file and
/// the line for a row whose cell count differs from the header's.
CsvTable readCsvTable(const std::string& path);

/// One simulate-layout folder.
struct SimulatedRun {
    std::string folder;
    TimeHistory channels;
    std::optional<TimeHistory> loads;
    nlohmann::json summary;
};

/// Reads channels.csv, summary.json and loads.csv of a simulate-layout folder (loads.csv
/// optional unless `withLoads`). @throws InputError naming a missing or malformed file.
SimulatedRun readSimulatedRun(const std::filesystem::path& folder, bool withLoads);

struct ReportInputs {
    std::string runFolder;
    RunManifest manifest;
    VehicleSpec vehicle;
    MeasuredDataset dataset;
    SimulatedRun initial;
    std::optional<SimulatedRun> calibrated;
    std::optional<CsvTable> rainflow, del, rangeMean;
    std::optional<nlohmann::json> calibration;
    std::optional<CsvTable> calibrationHistory;
    std::optional<nlohmann::json> diagnosis;
    std::optional<CsvTable> diagnosisSignature;  ///< diagnose/signature.csv
    /// Per optional step, why its page is empty (e.g. "not available in this build").
    std::string calibrationAbsence, diagnosisAbsence, loadsAbsence, calibratedAbsence;
};

/// @throws InputError naming the missing or malformed file.
ReportInputs readReportInputs(const std::string& runFolder);

/// A number from a summary.json path such as {"features", "pk1_mps2"}; NaN when absent or null.
double findSummaryNumber(const nlohmann::json& summary, const std::vector<std::string>& path);

}  // namespace forkbench

#include "reports/report_inputs.h"

#include "common/errors.h"
#include "common/json_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace forkbench {

namespace fs = std::filesystem;

int CsvTable::findColumn(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
        if (header[k] == name) return static_cast<int>(k);
    return -1;
}

double CsvTable::number(std::size_t row, std::size_t column) const {
    const std::string& cell = rows.at(row).at(column);
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE) {
        std::ostringstream msg;
        msg << file << ": line " << row + 2 << ", column " << header.at(column) << ": expected a number, got \""
            << cell << "\"";
        throw InputError(msg.str());
    }
    return x;
}

namespace {

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

std::string stepAbsence(const RunManifest& m, const std::string& step, const std::string& file) {
    const RunStep* s = m.findStep(step);
    if (s && s->status != "done") return s->summary.empty() ? s->status : s->summary;
    return "no " + file + " in the run folder";
}

std::optional<nlohmann::json> readOptionalJson(const fs::path& path) {
    if (!isFile(path)) return std::nullopt;
    nlohmann::json j = readJsonFile(path.string());
    if (!j.is_object()) throw InputError(path.string() + ": expected a JSON object");
    return j;
}

std::optional<CsvTable> readOptionalCsv(const fs::path& path) {
    if (!isFile(path)) return std::nullopt;
    return readCsvTable(path.string());
}

}  // namespace

SimulatedRun readSimulatedRun(const fs::path& folder, bool withLoads) {
    SimulatedRun run;
    run.folder = folder.string();
    const fs::path channels = folder / "channels.csv", summary = folder / "summary.json";
    if (!isFile(channels)) throw InputError(channels.string() + ": not found (the simulate step's channels)");
    if (!isFile(summary)) throw InputError(summary.string() + ": not found (the simulate step's summary)");
    CsvReadOptions options;
    options.defaultUnit = "m/s^2";
    run.channels = readTimeHistoryCsv(channels.string(), options);
    run.summary = readJsonFile(summary.string());
    if (!run.summary.is_object()) throw InputError(summary.string() + ": expected a JSON object");
    const fs::path loads = folder / "loads.csv";
    if (withLoads) {
        if (!isFile(loads)) throw InputError(loads.string() + ": not found (the simulate step's loads)");
        run.loads = readTimeHistoryCsv(loads.string());
    } else if (isFile(loads)) {
        run.loads = readTimeHistoryCsv(loads.string());
    }
    return run;
}

CsvTable readCsvTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open");
    CsvTable t;
    t.file = path;
    std::string line;
    if (!std::getline(in, line)) throw InputError(path + ": empty file (expected a header line)");
    t.header = splitCells(line);
    for (std::size_t n = 2; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        std::vector<std::string> cells = splitCells(line);
        if (cells.size() != t.header.size()) {
            std::ostringstream msg;
            msg << path << ": line " << n << ": " << cells.size() << " cells, the header has " << t.header.size();
            throw InputError(msg.str());
        }
        t.rows.push_back(std::move(cells));
    }
    return t;
}

double findSummaryNumber(const nlohmann::json& summary, const std::vector<std::string>& path) {
    const nlohmann::json* node = &summary;
    for (const auto& key : path) {
        if (!node->is_object() || !node->contains(key)) return std::numeric_limits<double>::quiet_NaN();
        node = &(*node)[key];
    }
    return node->is_number() ? node->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

ReportInputs readReportInputs(const std::string& runFolder) {
    ReportInputs in;
    in.runFolder = runFolder;
    in.manifest = readRunManifest(runFolder);
    const std::string where = (fs::path(runFolder) / "run.json").string();
    if (!isFile(in.manifest.vehicleFile))
        throw InputError(where + ": vehicle.file: \"" + in.manifest.vehicleFile + "\" not found");
    std::error_code ec;
    if (!fs::is_directory(in.manifest.testFolder, ec))
        throw InputError(where + ": test.folder: \"" + in.manifest.testFolder + "\" is not a folder");
    in.vehicle = readVehicleSpec(in.manifest.vehicleFile);
    in.dataset = readMeasuredDataset(in.manifest.testFolder);

    const fs::path root(runFolder);
    in.initial = readSimulatedRun(root / "simulate", true);
    if (isFile(root / "simulate-calibrated" / "channels.csv"))
        in.calibrated = readSimulatedRun(root / "simulate-calibrated", false);
    else
        in.calibratedAbsence = stepAbsence(in.manifest, "calibrate", "simulate-calibrated/channels.csv");

    in.rainflow = readOptionalCsv(root / "loads" / "rainflow.csv");
    in.del = readOptionalCsv(root / "loads" / "del.csv");
    in.rangeMean = readOptionalCsv(root / "loads" / "range_mean.csv");
    if (!in.rainflow || !in.del) in.loadsAbsence = stepAbsence(in.manifest, "loads", "loads/rainflow.csv and del.csv");

    in.calibration = readOptionalJson(root / "calibrate" / "calibration.json");
    if (!in.calibration) in.calibration = readOptionalJson(root / "calibrate" / "calibration.infeasible.json");
    in.calibrationHistory = readOptionalCsv(root / "calibrate" / "history.csv");
    if (!in.calibration) in.calibrationAbsence = stepAbsence(in.manifest, "calibrate", "calibrate/calibration.json");
    in.diagnosis = readOptionalJson(root / "diagnose" / "diagnosis.json");
    in.diagnosisSignature = readOptionalCsv(root / "diagnose" / "signature.csv");
    if (!in.diagnosis) in.diagnosisAbsence = stepAbsence(in.manifest, "diagnose", "diagnose/diagnosis.json");
    return in;
}

}  // namespace forkbench

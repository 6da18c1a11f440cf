#include "bench/vehicle_spec.h"
#include "measurement/measured_dataset.h"
#include "measurement/simulation.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "loads/loads_command.h"
#include "reports/run_manifest.h"
#include "reports/simulation_outputs.h"
#include "reports/test_report.h"
#include "tests/scratch_dir.h"

#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
const std::string kTest = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";

using testing_process::runShellCommand;

/// The text layer of one page (pdftotext from poppler-utils), or of all pages with page 0.
std::string pdfText(const fs::path& pdf, int page = 0) {
    const std::string range = page > 0 ? " -f " + std::to_string(page) + " -l " + std::to_string(page) : "";
    const testing_process::Result r = runShellCommand("pdftotext" + range + " '" + pdf.string() + "' -");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.out;
}

int pdfPageCount(const fs::path& pdf) {
    const testing_process::Result r = runShellCommand("pdfinfo '" + pdf.string() + "'");
    const auto at = r.out.find("Pages:");
    return at == std::string::npos ? -1 : std::stoi(r.out.substr(at + 6));
}

std::string fixed(double x, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, x);
    return text;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// One simulation for the whole suite: simulate/, loads/ and run.json written as `run` writes
/// them, with calibrate and diagnose recorded as not run.
class ReportFromRunFolder : public ::testing::Test {
protected:
    /// Named once, in the suite's set-up (scratchDir names it after the process there).
    static fs::path root() {
        static const fs::path folder = testing_scratch::scratchDir("report_test");
        return folder;
    }
    static fs::path run() { return root() / "run"; }

    static void SetUpTestSuite() {
        fs::remove_all(root());
        const VehicleSpec vehicle = readVehicleSpec(kVehicle);
        const TestDefinition test = readTestDefinition(kTest);
        const SimulationOutcome o = simulateBumpTest(vehicle, test);
        writeSimulationOutputs((run() / "simulate").string(), vehicle, test, o);
        LoadsCommandArguments loads;
        loads.input = (run() / "simulate" / "loads.csv").string();
        loads.out = (run() / "loads").string();
        runLoadsCommand(loads);

        const MeasuredDataset dataset = readMeasuredDataset(kTest);
        RunManifest m;
        m.forkbenchVersion = "test";
        m.gitRevision = "test";
        m.createdUtc = formatUtcNow();
        m.vehicleFile = fs::absolute(kVehicle).string();
        m.vehicleName = vehicle.name;
        m.testFolder = fs::absolute(kTest).string();
        m.testName = test.name;
        m.inputs = collectRunInputs(kVehicle, kTest, dataset.runFiles);
        m.steps = {{"simulate", "simulate", "done", "simulated", 0.0},
                   {"loads", "loads", "done", "counted", 0.0},
                   {"calibrate", "calibrate", "not_available", "not run by this test", 0.0},
                   {"diagnose", "diagnose", "not_available", "not run by this test", 0.0}};
        writeJsonFile((run() / "run.json").string(), makeRunManifestJson(m));
    }
    static void TearDownTestSuite() { fs::remove_all(root()); }

    static nlohmann::json summary() { return readJsonFile((run() / "simulate" / "summary.json").string()); }
};

TEST_F(ReportFromRunFolder, HasItsPagesAndTheKeyNumbersOfTheSummary) {
    const fs::path pdf = run() / "report.pdf";
    const ReportResult r = writeTestReport(run().string(), pdf.string());
    ASSERT_TRUE(fs::is_regular_file(pdf));
    EXPECT_FALSE(fs::exists(pdf.string() + ".tmp"));
    EXPECT_EQ(r.pages, 11);
    EXPECT_EQ(pdfPageCount(pdf), 11);

    const nlohmann::json s = summary();
    const std::string text = pdfText(pdf);
    const double pk1 = s["features"]["pk1_mps2"].get<double>(), pk2 = s["features"]["pk2_mps2"].get<double>();
    const double pitch = s["features"]["pitch_hz"].get<double>();
    const double hubFl = s["static_hub_force_N"]["FL"].get<double>();
    EXPECT_TRUE(contains(text, fixed(pk1, 2))) << "pk1 " << fixed(pk1, 2);
    EXPECT_TRUE(contains(text, fixed(pk2, 2))) << "pk2 " << fixed(pk2, 2);
    EXPECT_TRUE(contains(text, fixed(pitch, 3))) << "pitch " << fixed(pitch, 3);
    EXPECT_TRUE(contains(text, fixed(hubFl / 1000.0, 2) + " kN")) << "static FL hub force " << fixed(hubFl / 1000.0, 2);

    // The vehicle file's hash as coreutils computes it, on the title page.
    const testing_process::Result sha = runShellCommand("sha256sum '" + kVehicle + "'");
    ASSERT_EQ(sha.code, 0) << sha.out;
    EXPECT_TRUE(contains(pdfText(pdf, 1), sha.out.substr(0, 64))) << sha.out;

    // Each page in its place; the steps that did not run say so.
    const char* const titles[] = {"forkbench virtual test report", "FL_az: measured runs", "Every channel",
                                  "PSD with the modes", "band-passed hubs", "FL hub force", "Durability",
                                  "Model updating: verdict", "Model updating: parameters", "Diagnosis",
                                  "own physics"};
    for (int page = 1; page <= 11; ++page)
        EXPECT_TRUE(contains(pdfText(pdf, page), titles[page - 1])) << "page " << page << ": " << titles[page - 1];
    EXPECT_TRUE(contains(pdfText(pdf, 8), "Calibration: not run"));
    EXPECT_TRUE(contains(pdfText(pdf, 9), "Calibration: not run"));
    EXPECT_TRUE(contains(pdfText(pdf, 10), "Diagnosis: not run"));
    EXPECT_TRUE(contains(pdfText(pdf, 11), "Diagnosis: not run"));
    EXPECT_TRUE(contains(pdfText(pdf, 1), "calibration and diagnosis not run"));

    // The CSV bundle beside the PDF.
    std::ifstream features(run() / "report_data" / "features.csv");
    std::string header;
    std::getline(features, header);
    EXPECT_EQ(header, "feature,unit,measured,simulated,simulated_error_pct,calibrated,calibrated_error_pct,tolerance_pct");
    for (const char* file : {"psd_FL_az.csv", "spectrogram_FL_az.csv", "bandpass_hubs.csv"})
        EXPECT_TRUE(fs::is_regular_file(run() / "report_data" / file)) << file;
}

TEST_F(ReportFromRunFolder, ShowsCalibrationAndDiagnosisFilesWhenTheyExist) {
    const fs::path full = root() / "run_full";
    fs::remove_all(full);
    fs::copy(run(), full, fs::copy_options::recursive);
    // The layouts of docs/interface.md; the updated simulation is the same run here, so its
    // curves coincide with the first one's: this checks that the pages read and show the files.
    fs::copy(full / "simulate", full / "simulate-calibrated", fs::copy_options::recursive);
    const nlohmann::json target = {{"measured", 19.86}, {"initial", 31.0}, {"calibrated", 20.47},
                                   {"error_pct", 3.07},  {"tolerance_pct", 10}, {"pass", true}};
    const nlohmann::json missed = {{"measured", 3.785}, {"initial", 2.585}, {"calibrated", 3.52},
                                   {"error_pct", -7.0}, {"tolerance_pct", 5}, {"pass", false}};
    writeJsonFile((full / "calibrate" / "calibration.json").string(),
                  {{"algorithm", "cobyla"},
                   {"objective", "published"},
                   {"evaluations", 3},
                   {"feasible", false},
                   {"parameters",
                    {{{"name", "front_ground_K"}, {"initial", 6e6}, {"calibrated", 4.4e6}, {"lower", 1e6},
                      {"upper", 2e7}, {"identifiable", true}},
                     {{"name", "rear_bushing_Ctz"}, {"initial", 1.7e5}, {"calibrated", 1.7e5}, {"lower", 1e4},
                      {"upper", 1e6}, {"identifiable", false}}}},
                   {"targets", {{"pk1", target}, {"pk2", target}, {"pitch_hz", missed}}}});
    writeFileAtomically((full / "calibrate" / "history.csv").string(),
                        "stream,step,status,objective,feasible,message\n0,0,ok,11.1,1,\n0,1,ok,4.2,0,\n0,2,ok,0.61,1,\n");
    writeJsonFile((full / "diagnose" / "diagnosis.json").string(),
                  {{"verdict", {{"cause", "battery_rattle"}, {"evidence", {"burst after each front rebound"}}}},
                   {"symptoms", {{{"name", "burst after the front rebound"}, {"channel", "CH_az"}, {"value", 0.8},
                                  {"unit", "m/s^2"}}}},
                   {"candidates", {{{"id", "rear_backlash"}, {"heldout_residual_gain_pct", 2.5}, {"criterion_name", "aic"},
                                    {"criterion", 10.0}, {"parameters", {{"gap_m", 0.002}}},
                                    {"absorbing", {{{"parameter", "rear_backlash.gap_m"}}}},
                                    {"physical", false},
                                    {"rejected_because", {"absorbing: rear_backlash.gap_m at its widest"}}},
                                   {{"id", "battery_rattle"}, {"heldout_residual_gain_pct", 12.5},
                                    {"criterion_name", "aic"}, {"criterion", -4.0},
                                    {"parameters", {{"battery_gap_m", 0.003}}}}}},
                   {"baseline", {{"heldout_residual_rms_mps2", 2.4}, {"targets", nlohmann::json::object()}}},
                   {"extended", {{"heldout_residual_rms_mps2", 2.1}, {"targets", nlohmann::json::object()}}}});

    const fs::path pdf = full / "report.pdf";
    EXPECT_EQ(writeTestReport(full.string(), pdf.string()).pages, 11);
    // The published layout has no record section and no held-out check: the pages say so and
    // still show what the file has.
    const std::string calibration = pdfText(pdf, 8) + pdfText(pdf, 9);
    for (const char* part : {"cobyla", "NOT feasible", "The study's problem", "no held-out check", "failed targets: pitch_hz",
                             "no record section", "hub_FL_Fz before updating", "front_ground_K", "rear_bushing_Ctz",
                             "not fixed", "20.47", "-7.00", "fail", "pass", "objective per evaluation"})
        EXPECT_TRUE(contains(calibration, part)) << part;
    const std::string diagnosis = pdfText(pdf, 10);
    for (const char* part : {"Named cause: battery_rattle", "burst after the front rebound", "rear_backlash", "+12.5",
                             "battery_gap_m", "2.100"})
        EXPECT_TRUE(contains(diagnosis, part)) << part;
    EXPECT_TRUE(contains(pdfText(pdf, 1), "Diagnosis names battery_rattle"));
    EXPECT_TRUE(contains(pdfText(pdf, 2), "after updating"));
    EXPECT_FALSE(contains(diagnosis, "Diagnosis: not run"));
    // The checks page: no signature.csv here, the candidates' checks and reasons all the same.
    const std::string checks = pdfText(pdf, 11);
    for (const char* part : {"own physics", "signature.csv is absent", "absorbing: rear_backlash.gap_m at its widest",
                             "no pool of free base terms"})
        EXPECT_TRUE(contains(checks, part)) << part;

    // With the signature series the page plots it, titled by the named cause and its band.
    nlohmann::json withPlot = readJsonFile((full / "diagnose" / "diagnosis.json").string());
    withPlot["signature_plot"] = {{"file", "signature.csv"}, {"model", "battery_rattle"}, {"named", true},
                                  {"band", "40-285 Hz"}, {"channels", {"CH_az", "SE_az"}}};
    writeJsonFile((full / "diagnose" / "diagnosis.json").string(), withPlot);
    std::string csv = "time_s,measured_heldout [m/s^2],base [m/s^2],extended [m/s^2],in_signature\n";
    for (int k = 0; k < 200; ++k)
        csv += std::to_string(0.7 + 0.005 * k) + "," + std::to_string(0.1 + 0.01 * (k % 7)) + ",0.05," +
               std::to_string(0.09 + 0.01 * (k % 5)) + "," + (k > 20 && k < 120 ? "1" : "0") + "\n";
    writeFileAtomically((full / "diagnose" / "signature.csv").string(), csv);
    EXPECT_EQ(writeTestReport(full.string(), pdf.string()).pages, 11);
    const std::string plotted = pdfText(pdf, 11);
    for (const char* part : {"Named cause battery_rattle: its signature", "40-285 Hz", "signature windows"})
        EXPECT_TRUE(contains(plotted, part)) << part;
    EXPECT_FALSE(contains(plotted, "signature.csv is absent"));
}

/// A record-objective calibration.json as calibrate writes it (calibration/record_calibration.cpp
/// and heldout_record.cpp), better on the fitted runs and worse on the held-out ones, with
/// `parameterCount` parameters (the first without an interval).
nlohmann::json recordCalibration(int parameterCount) {
    nlohmann::json parameters = nlohmann::json::array();
    for (int k = 0; k < parameterCount; ++k) {
        const double initial = 1e5 * (k + 1), calibrated = 1.2e5 * (k + 1);
        parameters.push_back({{"name", "param_" + std::to_string(k) + ".K"}, {"unit", "N/m"}, {"scale", "log"},
                              {"initial", initial}, {"calibrated", calibrated}, {"lower", 0.1 * initial},
                              {"upper", 10 * initial}, {"change_pct", 20.0},
                              {"ci95", k == 0 ? nlohmann::json(nullptr) : nlohmann::json{0.9 * calibrated, 1.1 * calibrated}},
                              {"standard_error_z", k == 0 ? nlohmann::json(nullptr) : nlohmann::json(0.05)},
                              {"identifiable", k != 0}});
    }
    auto target = [](double measured, double initial, double calibrated, double tolerance) {
        const double e = 100 * (calibrated - measured) / measured;
        return nlohmann::json{{"measured", measured},        {"initial", initial},
                              {"calibrated", calibrated},    {"initial_error_pct", 100 * (initial - measured) / measured},
                              {"error_pct", e},              {"tolerance_pct", tolerance},
                              {"pass", std::abs(e) <= tolerance}};
    };
    auto half = [](double measured, double before, double after, double rBefore, double rAfter) {
        return nlohmann::json{{"measured_rms_mps2", measured}, {"rms_initial_mps2", before}, {"rms_calibrated_mps2", after},
                              {"correlation_initial", rBefore}, {"correlation_calibrated", rAfter}};
    };
    auto features = [](double pk1, double pk2, double pitch, double bounce) {
        return nlohmann::json{{"pk1_mps2", pk1},        {"pk2_mps2", pk2},           {"lines_found", true},
                              {"pitch_hz", pitch},      {"bounce_hz", bounce},       {"pitch_above_bounce", pitch > bounce},
                              {"lines_error", ""}};
    };
    auto comparison = [&](double relativeMs, const nlohmann::json& f, bool patternMatches) {
        return nlohmann::json{{"relative_mean_square", relativeMs}, {"features", f},       {"pk1_error_pct", 4.1},
                              {"pk2_error_pct", -12.5},            {"pitch_error_pct", 2.2}, {"bounce_error_pct", -3.3},
                              {"pattern_matches", patternMatches}};
    };
    const std::string verdict = "WORSE on held-out data: relative RMS residual of the even runs' record 0.612 -> 0.655 "
                                "(7.03 %)";
    const nlohmann::json record = {
        {"description", "the channels low-passed at 6 Hz; fit: the odd runs' average, heldout: the even runs'"},
        {"window_s", {1.12, 2.95}},
        {"fit_runs", 2},
        {"heldout_runs", 1},
        {"channels",
         {{{"channel", "FL_az"}, {"fit", half(4.1, 3.2, 2.25, 0.61, 0.83)}, {"heldout", half(4.0, 3.1, 3.35, 0.6, 0.55)}},
          {{"channel", "RL_az"}, {"fit", half(2.2, 1.9, 1.5, 0.42, 0.7)}, {"heldout", half(2.3, 1.8, 1.95, 0.44, 0.4)}},
          {{"channel", "CH_az"}, {"fit", half(1.5, 1.1, 0.95, 0.5, 0.66)}, {"heldout", half(1.4, 1.0, 1.05, 0.5, 0.48)}}}},
        {"measured", {{"fit", features(19.86, 8.1, 2.71, 2.12)}, {"heldout", features(20.3, 7.7, 2.69, 2.15)}}},
        {"fit",
         {{"initial", comparison(0.52, features(31.0, 7.0, 2.05, 2.4), false)},
          {"calibrated", comparison(0.31, features(20.6, 6.9, 2.76, 2.05), true)}}},
        {"heldout",
         {{"initial", comparison(0.3745, features(31.0, 7.0, 2.05, 2.4), false)},
          {"calibrated", comparison(0.429, features(20.6, 6.9, 2.76, 2.05), true)}}},
        {"heldout_worse", true},
        {"verdict", verdict}};
    return {{"algorithm", "lm"},
            {"objective", "record"},
            {"evaluations", 57},
            {"feasible", true},
            {"converged", true},
            {"targets_failed", {"pk2"}},
            {"solver", {{"status", "CONVERGENCE"}, {"iterations", 4}}},
            {"parameters", parameters},
            {"targets",
             {{"pk1", target(19.86, 31.0, 20.6, 10)},
              {"pk2", target(8.1, 7.0, 6.9, 10)},
              {"pitch_hz", target(2.71, 2.05, 2.76, 5)},
              {"bounce_hz", target(2.12, 2.4, 2.05, 5)},
              {"pattern",
               {{"measured_pitch_above_bounce", true}, {"initial_matches", false}, {"calibrated_matches", true},
                {"pass", true}}}}},
            {"record", record},
            {"heldout_worse", true},
            {"verdict", verdict},
            {"warnings", {"the calibrated model is " + verdict, "failed on target pk2: outside its tolerance after the fit",
                          "the data do not fix 1 of " + std::to_string(parameterCount) + " parameters"}}};
}

TEST_F(ReportFromRunFolder, ARecordCalibrationWorseOnHeldOutDataSaysSoInRedWithEveryChannelAndParameter) {
    const fs::path folder = root() / "run_record";
    fs::remove_all(folder);
    fs::copy(run(), folder, fs::copy_options::recursive);
    fs::copy(folder / "simulate", folder / "simulate-calibrated", fs::copy_options::recursive);
    // More parameters than the usual row height fits: the compact rows must still show them all.
    const int parameterCount = 22;
    writeJsonFile((folder / "calibrate" / "calibration.json").string(), recordCalibration(parameterCount));
    writeFileAtomically((folder / "calibrate" / "history.csv").string(),
                        "stream,step,status,objective,feasible,message\n0,0,ok,1204.6,1,\n0,1,ok,1179.6,1,\n0,2,ok,950.2,1,\n");

    const fs::path pdf = folder / "report.pdf";
    const ReportResult r = writeTestReport(folder.string(), pdf.string());
    EXPECT_EQ(r.pages, 11);
    EXPECT_TRUE(contains(r.verdict, "worse on held-out data")) << r.verdict;
    EXPECT_TRUE(contains(pdfText(pdf, 1), "worse on held-out data"));

    const std::string verdictPage = pdfText(pdf, 8);
    for (const char* part :
         {"The record objective", "odd", "held out", "objective record", "converged", "WORSE on held-out data",
          "failed targets: pk2", "bounce [Hz], in phase", "pitch [Hz], antiphase", "line order", "pitch > bounce",
          "pitch < bounce", "reversed", "FL_az", "RL_az", "CH_az", "fitted (odd runs)", "held out (even runs)",
          "all, relative", "0.655", "3.350", "0.550", "hub_FL_Fz before updating", "hub_FL_Fz after updating"})
        EXPECT_TRUE(contains(verdictPage, part)) << part;
    // The verdict is the box, not a warning line repeated under it.
    EXPECT_FALSE(contains(verdictPage, "warning: the calibrated model is")) << verdictPage;

    const std::string parametersPage = pdfText(pdf, 9);
    for (int k = 0; k < parameterCount; ++k)
        EXPECT_TRUE(contains(parametersPage, "param_" + std::to_string(k) + ".K")) << k;
    for (const char* part : {"95 % interval", "not fixed", "2.16e+05", "2.64e+05", "objective per evaluation"})
        EXPECT_TRUE(contains(parametersPage, part)) << part;
    EXPECT_FALSE(contains(parametersPage, "more in calibration.json"));
}

TEST_F(ReportFromRunFolder, ACalibrationBetterOnHeldOutDataSaysBetter) {
    const fs::path folder = root() / "run_record_better";
    fs::remove_all(folder);
    fs::copy(run(), folder, fs::copy_options::recursive);
    nlohmann::json cal = recordCalibration(3);
    cal["heldout_worse"] = false;
    cal["record"]["heldout_worse"] = false;
    cal["verdict"] = cal["record"]["verdict"] = "better on held-out data: relative RMS residual of the even runs' record "
                                                "0.612 -> 0.58 (-5.23 %)";
    cal["warnings"] = nlohmann::json::array();
    writeJsonFile((folder / "calibrate" / "calibration.json").string(), cal);

    const fs::path pdf = folder / "report.pdf";
    const ReportResult r = writeTestReport(folder.string(), pdf.string());
    EXPECT_TRUE(contains(r.verdict, "better on held-out data")) << r.verdict;
    EXPECT_FALSE(contains(r.verdict, "worse")) << r.verdict;
    const std::string verdictPage = pdfText(pdf, 8);
    EXPECT_TRUE(contains(verdictPage, "better on held-out data"));
    // Without simulate-calibrated/loads.csv the hub panel shows the model before updating alone.
    EXPECT_TRUE(contains(verdictPage, "before updating only"));
}

TEST_F(ReportFromRunFolder, AFolderWithoutRunJsonIsAnInputErrorAndWritesNoPdf) {
    const fs::path empty = root() / "not_a_run";
    fs::create_directories(empty);
    try {
        writeTestReport(empty.string(), (empty / "report.pdf").string());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "run.json")) << e.what();
    }
    EXPECT_FALSE(fs::exists(empty / "report.pdf"));
    const testing_process::Result r = runShellCommand(std::string("'") + FORKBENCH_EXECUTABLE + "' report --from '" + empty.string() +
                                    "' --out '" + (empty / "r.pdf").string() + "'");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "run.json")) << r.out;
}

TEST(RunCommand, AMissingInputIsExitCode2NamingTheFileAndTheWorkingDirectory) {
    const fs::path out = fs::path(testing_scratch::scratchDir("run_missing_input"));
    fs::remove_all(out);
    const testing_process::Result r = runShellCommand("cd '" + fs::temp_directory_path().string() + "' && '" + FORKBENCH_EXECUTABLE +
                                    "' run --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "data/vehicles/traigo80/vehicle.json")) << r.out;
    EXPECT_TRUE(contains(r.out, "working directory")) << r.out;
    EXPECT_FALSE(fs::exists(out / "run.json"));
}

}  // namespace

#include "bench/vehicle_spec.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/test_definition.h"
#include "measurement/lift_cycle_simulation.h"
#include "reports/load_case_checks.h"
#include "reports/load_case_durability.h"
#include "reports/load_case_inputs.h"
#include "reports/load_case_report.h"
#include "reports/simulation_outputs.h"
#include "tests/scratch_dir.h"
#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";
const std::string kStopTest = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-lowering-onto-stop-2t";

std::string pdfText(const fs::path& pdf, int page) {
    const auto r = testing_process::runShellCommand("pdftotext -f " + std::to_string(page) + " -l " +
                                                    std::to_string(page) + " '" + pdf.string() + "' -");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.out;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The cells of one row of a CSV whose first cell is `first`.
std::vector<std::string> csvRow(const fs::path& csv, const std::string& first) {
    std::ifstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        if (!cells.empty() && cells[0] == first) return cells;
    }
    return {};
}

/// One lowering onto the bottom stops for the suite, written as `forkbench simulate` writes it.
class LoadCaseReportOfALiftRun : public ::testing::Test {
protected:
    static fs::path root() {
        static const fs::path folder = testing_scratch::scratchDir("load_case_report");
        return folder;
    }
    static fs::path simulate() { return root() / "simulate"; }

    static void SetUpTestSuite() {
        fs::remove_all(root());
        const VehicleSpec vehicle = readVehicleSpec(kVehicle);
        const TestDefinition test = readTestDefinition(kStopTest);
        writeLiftCycleOutputs(simulate().string(), vehicle, test, simulateLiftCycle(vehicle, test));
    }
    static void TearDownTestSuite() { fs::remove_all(root()); }
};

TEST_F(LoadCaseReportOfALiftRun, HasTheLiftAndMastPagesAndPassesItsChecks) {
    ASSERT_TRUE(isSimulateFolder(simulate().string()));
    // The mast is rigid: its stops' and rollers' friction forces are no tilt cylinders.
    const LoadCaseChannels names = readLoadCaseInputs(simulate().string()).names;
    EXPECT_TRUE(names.heldCylinders.empty());
    EXPECT_EQ(names.liftCylinders.size(), 2u);
    EXPECT_EQ(names.chains.size(), 2u);
    const fs::path pdf = root() / "out" / "report.pdf";
    const ReportResult r = writeLoadCaseReport(simulate().string(), pdf.string());
    EXPECT_EQ(r.pages, 5);  // title, wheels, lift, mast, durability
    EXPECT_TRUE(fs::is_regular_file(pdf));
    const std::string title = pdfText(pdf, 1);
    EXPECT_TRUE(contains(title, "lift_cycle")) << title;
    EXPECT_TRUE(contains(title, "lift pressure at rest")) << title;
    EXPECT_TRUE(contains(title, "chains only pull")) << title;
    EXPECT_FALSE(contains(title, "fail")) << title;
    EXPECT_TRUE(contains(pdfText(pdf, 3), "Mast: the lift"));
    EXPECT_TRUE(contains(pdfText(pdf, 4), "roller loads"));
    EXPECT_TRUE(contains(pdfText(pdf, 5), "lift_stops_absorbed") || contains(pdfText(pdf, 5), "carriage_stop_F"));
}

TEST_F(LoadCaseReportOfALiftRun, DurabilityCsvHoldsTheRecordsOwnExtremes) {
    const fs::path pdf = root() / "csv" / "case.pdf";
    const ReportResult r = writeLoadCaseReport(simulate().string(), pdf.string());
    EXPECT_EQ(r.dataFolder, (root() / "csv" / "case_data").string());
    const TimeHistory loads = readTimeHistoryCsv((simulate() / "loads.csv").string());
    for (const std::string channel : {"stage_stop_F", "chain_L_T", "lift_L_p"}) {
        const Channel* c = loads.find(channel);
        ASSERT_NE(c, nullptr) << channel;
        const auto hi = std::max_element(c->values.begin(), c->values.end());
        const auto lo = std::min_element(c->values.begin(), c->values.end());
        const auto row = csvRow(fs::path(r.dataFolder) / "load_case_durability.csv", channel);
        ASSERT_GE(row.size(), 9u) << channel;
        EXPECT_NEAR(std::stod(row[2]), *hi, 1e-6 * std::max(1.0, std::abs(*hi))) << channel;
        EXPECT_NEAR(std::stod(row[3]), loads.time_s[static_cast<std::size_t>(hi - c->values.begin())], 1e-9) << channel;
        EXPECT_NEAR(std::stod(row[4]), *lo, 1e-6 * std::max(1.0, std::abs(*lo))) << channel;
        // No rainflow range exceeds the record's span (the CSV's 9 significant digits round
        // by up to 5e-9 of the value: the full span itself may print a hair above it).
        EXPECT_LE(std::stod(row[6]), (*hi - *lo) * (1 + 1e-8)) << channel;
    }
    // The stage's bottom buffers took the lowered load: the stop force rises from zero.
    EXPECT_GT(std::stod(csvRow(fs::path(r.dataFolder) / "load_case_durability.csv", "stage_stop_F")[2]), 0.0);
}

TEST_F(LoadCaseReportOfALiftRun, ACheckFailsWhenTheRunContradictsTheHandStatics) {
    LoadCaseInputs in = readLoadCaseInputs(simulate().string());
    in.run.summary["lift"]["start_pressure_Pa"] = 1.05 * in.run.summary["lift"]["static_pressure_hand_Pa"].get<double>();
    const auto checks = checkLoadCase(in);
    const auto pressure = std::find_if(checks.begin(), checks.end(),
                                       [](const LoadCaseCheck& c) { return contains(c.what, "lift pressure"); });
    ASSERT_NE(pressure, checks.end());
    EXPECT_FALSE(pressure->pass);
    in.run.summary["weight_N"] = 0.99 * in.run.summary["weight_N"].get<double>();
    EXPECT_FALSE(checkLoadCase(in).front().pass);
}

TEST_F(LoadCaseReportOfALiftRun, ARunFolderIsNotASimulateFolderAndBadKindsAreNamed) {
    const fs::path copy = root() / "copy";
    fs::remove_all(copy);
    fs::copy(simulate(), copy);
    writeFileAtomically((copy / "run.json").string(), "{}");
    EXPECT_FALSE(isSimulateFolder(copy.string()));
    fs::remove(copy / "run.json");

    nlohmann::json summary = readLoadCaseInputs(copy.string()).run.summary;
    summary["kind"] = "towing";
    writeJsonFile((copy / "summary.json").string(), summary);
    try {
        readLoadCaseInputs(copy.string());
        FAIL() << "a kind outside bump, braking, lift_cycle was accepted";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "summary.json: kind")) << e.what();
        EXPECT_TRUE(contains(e.what(), "towing")) << e.what();
    }
    summary["kind"] = "braking";
    writeJsonFile((copy / "summary.json").string(), summary);
    try {
        readLoadCaseInputs(copy.string());
        FAIL() << "a braking folder without motion.csv was accepted";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "motion.csv")) << e.what();
    }
}

}  // namespace

/// A cosine of amplitude A over n whole periods, from a peak to a peak: n cycles of range 2A
/// (as full or half cycles), so every DEL is 2A (n / n_eq)^(1/m): a hand calculation of the
/// rainflow count and Basquin's sum.
TEST(LoadChannelFigures, ASineGivesItsRangeCyclesAndDamageEquivalentLoads) {
    TimeHistory h;
    Channel c{"f", "N", {}};
    const double amplitude = 1500.0, rate = 1000.0;
    const int periods = 20;
    for (int k = 0; k <= periods * 100; ++k) {
        h.time_s.push_back(k / rate);
        c.values.push_back(amplitude * std::cos(2 * M_PI * k / 100.0));
    }
    h.channels.push_back(c);
    DurabilitySettings settings;
    settings.equivalentCycles = 1e3;
    const auto rows = calcLoadChannelFigures(h, {"absent", "f"}, settings);
    ASSERT_EQ(rows.size(), 1u);
    const LoadChannelFigures& f = rows.front();
    EXPECT_NEAR(f.max, amplitude, 1e-9);
    EXPECT_NEAR(f.maxTime_s, 0.0, 1e-12);
    EXPECT_NEAR(f.minTime_s, 0.05, 1e-12);
    EXPECT_NEAR(f.min, -amplitude, 1e-9);
    EXPECT_NEAR(f.largestRange, 2 * amplitude, 1e-9);
    EXPECT_NEAR(f.cycles, periods, 1e-12);
    ASSERT_EQ(f.del.size(), settings.snExponents.size());
    for (std::size_t i = 0; i < f.del.size(); ++i) {
        const double m = settings.snExponents[i];
        EXPECT_NEAR(f.del[i], 2 * amplitude * std::pow(periods / settings.equivalentCycles, 1 / m), 1e-9 * amplitude);
    }
}

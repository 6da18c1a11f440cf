#include "measurement/measured_dataset.h"
#include "common/errors.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

/// A small dataset: 100 Hz, 0.05 s (5 rows), sensors FL and RL.
struct TinyDataset {
    std::string header = "time_s,FL_ax,FL_az,RL_ax,RL_az";
    std::string extraJson = "";
    int rows = 5;
    int runs = 2;
    double step = 0.01;

    std::string write(const std::string& name) const {
        const fs::path dir = fs::path(testing_scratch::scratchDir("md_" + name));
        fs::remove_all(dir);
        fs::create_directories(dir / "runs");
        std::ofstream(dir / "test.json")
            << R"({"sample_rate_hz": 100, "lowpass_hz": 40, "speed_kmh": 11,
                  "obstacle": {"shape": "trapezoid", "height_m": 0.033, "top_width_m": 0.2,
                               "ramp_width_m": 0.05, "x_position_m": 2.45},
                  "front_impact_time_s": 0.01, "record_length_s": 0.05,
                  "sensors": ["FL", "RL"])"
            << extraJson << "}";
        writeCsv(dir / "average.csv", 0.0);
        for (int r = 1; r <= runs; ++r) {
            std::ostringstream file;
            file << "run_" << (r < 10 ? "0" : "") << r << ".csv";
            writeCsv(dir / "runs" / file.str(), r % 2 == 0 ? 1.0 : -1.0);
        }
        return dir.string();
    }

    void writeCsv(const fs::path& path, double offset) const {
        std::ofstream out(path);
        out << header << "\n";
        const std::size_t columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ','));
        for (int k = 0; k < rows; ++k) {
            out << k * step;
            for (std::size_t c = 0; c < columns; ++c) out << "," << 0.1 * k + c + offset;
            out << "\n";
        }
    }
};

std::string readError(const std::string& folder) {
    try {
        readMeasuredDataset(folder);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(MeasuredDataset, ReadsAverageAndRunsInOrder) {
    TinyDataset d;
    d.runs = 3;
    d.extraJson = R"(, "runs": 3, "units": "m/s^2")";
    const MeasuredDataset data = readMeasuredDataset(d.write("valid"));
    EXPECT_EQ(data.average.sampleCount(), 5u);
    ASSERT_EQ(data.runs.size(), 3u);
    EXPECT_NE(data.runFiles[2].find("run_03.csv"), std::string::npos);
    EXPECT_DOUBLE_EQ(data.runs[1].get("FL_az").values[0], 2.0);  // column 1 + offset +1
    EXPECT_EQ(data.average.get("RL_ax").unit, "m/s^2");
}

TEST(MeasuredDataset, ColumnOfAnUndeclaredSensorNamesFileLineAndColumn) {
    TinyDataset d;
    d.header = "time_s,FL_ax,FL_az,RL_ax,RL_az,XX_az";
    const std::string msg = readError(d.write("undeclared"));
    EXPECT_NE(msg.find("average.csv"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 1, column 6"), std::string::npos) << msg;
    EXPECT_NE(msg.find("XX_az"), std::string::npos) << msg;
}

TEST(MeasuredDataset, SensorWithoutItsZColumnIsRejected) {
    TinyDataset d;
    d.header = "time_s,FL_ax,FL_az,RL_ax";
    const std::string msg = readError(d.write("noz"));
    EXPECT_NE(msg.find("RL_az"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
}

TEST(MeasuredDataset, UnitOtherThanMetresPerSecondSquaredIsRejected) {
    TinyDataset d;
    d.header = "time_s,FL_ax,FL_az [g],RL_ax,RL_az";
    const std::string msg = readError(d.write("unit"));
    EXPECT_NE(msg.find("average.csv: line 1, column 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"g\""), std::string::npos) << msg;
}

TEST(MeasuredDataset, WrongRowCountNamesTheLine) {
    TinyDataset d;
    d.rows = 4;
    std::string msg = readError(d.write("short"));
    EXPECT_NE(msg.find("average.csv: line 5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected 5"), std::string::npos) << msg;
    d.rows = 7;
    msg = readError(d.write("long"));
    EXPECT_NE(msg.find("average.csv: line 7"), std::string::npos) << msg;
}

TEST(MeasuredDataset, TimeStepOtherThanTheSampleRateIsRejected) {
    TinyDataset d;
    d.step = 0.02;
    const std::string msg = readError(d.write("step"));
    EXPECT_NE(msg.find("line 3, column time_s"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.01"), std::string::npos) << msg;
}

TEST(MeasuredDataset, DeclaredRunCountMustMatchTheFiles) {
    TinyDataset d;
    d.extraJson = R"(, "runs": 3)";
    const std::string msg = readError(d.write("runs"));
    EXPECT_NE(msg.find("test.json: runs"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 run files"), std::string::npos) << msg;
}

TEST(MeasuredDataset, DeclaredChannelsMustMatchTheHeader) {
    TinyDataset d;
    d.extraJson = R"(, "channels": ["FL_ax", "FL_az", "FL_ay", "RL_ax", "RL_az"])";
    const std::string msg = readError(d.write("channels"));
    EXPECT_NE(msg.find("FL_ay"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(MeasuredDataset, GapInRunNumbersIsRejected) {
    TinyDataset d;
    const std::string folder = d.write("gap");
    fs::rename(fs::path(folder) / "runs" / "run_02.csv", fs::path(folder) / "runs" / "run_03.csv");
    const std::string msg = readError(folder);
    EXPECT_NE(msg.find("run 2 is missing"), std::string::npos) << msg;
}

TEST(MeasuredDataset, OptionalYColumnIsAccepted) {
    TinyDataset d;
    d.header = "time_s,FL_ax,FL_ay,FL_az,RL_ax,RL_az";
    EXPECT_EQ(readMeasuredDataset(d.write("y")).average.channels.size(), 5u);
}

TEST(RunRepeatability, StandardDeviationAcrossRunsMatchesItsDefinition) {
    // Runs at offsets -1, +1, -1: mean -1/3, sample variance ((2/3)^2 * 2 + (4/3)^2) / 2 = 4/3.
    TinyDataset d;
    d.runs = 3;
    const MeasuredDataset data = readMeasuredDataset(d.write("repeat"));
    const RunRepeatability r = calcRunRepeatability(data.runs);
    ASSERT_EQ(r.channels.size(), 4u);
    EXPECT_EQ(r.channels[1].channel, "FL_az");
    for (double s : r.stdDev_mps2.get("RL_az").values) EXPECT_NEAR(s, std::sqrt(4.0 / 3.0), 1e-12);
    EXPECT_NEAR(r.channels[3].stdDevRms_mps2, std::sqrt(4.0 / 3.0), 1e-12);
    EXPECT_EQ(r.stdDev_mps2.time_s, data.runs[0].time_s);
    EXPECT_THROW(calcRunRepeatability({data.runs[0]}), InputError);
}

TEST(MeasuredDataset, BundledDatasetReadsAndRearHubsScatterMoreThanFronts) {
    const MeasuredDataset data = readMeasuredDataset(std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh");
    EXPECT_EQ(data.runs.size(), 15u);
    EXPECT_EQ(data.average.channels.size(), 12u);
    EXPECT_EQ(data.average.sampleCount(), 10000u);
    const RunRepeatability r = calcRunRepeatability(data.runs);
    double front = 0, rear = 0;
    for (const auto& c : r.channels) {
        if (c.channel == "FL_az") front = c.stdDevRms_mps2;
        if (c.channel == "RL_az") rear = c.stdDevRms_mps2;
    }
    // The study: front hubs repeat best, rear channels vary more.
    EXPECT_GT(front, 0.0);
    EXPECT_GT(rear, 2.0 * front);
}

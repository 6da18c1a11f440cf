#include "common/errors.h"
#include "loads/time_history.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace forkbench;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::path(testing_scratch::scratchDir("th_" + name));
    std::ofstream(path) << text;
    return path.string();
}
std::string readError(const std::string& path) {
    try {
        readTimeHistoryCsv(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(TimeHistoryCsv, RoundTripKeepsNamesUnitsAndValues) {
    TimeHistory h;
    for (int k = 0; k < 5; ++k) h.time_s.push_back(k / 2000.0);
    auto& f = h.add("hub_FL_Fz", "N");
    f.values = {1.0, -2.5, 3.25e4, 0.0, 1e-7};
    auto& a = h.add("FL_az", "");
    a.values = {0.1, 0.2, 0.3, 0.4, 0.5};
    const auto path = testing_scratch::scratchDir("th_roundtrip.csv");
    writeTimeHistoryCsv(path, h);
    const TimeHistory r = readTimeHistoryCsv(path);
    ASSERT_EQ(r.channels.size(), 2u);
    EXPECT_EQ(r.channels[0].name, "hub_FL_Fz");
    EXPECT_EQ(r.channels[0].unit, "N");
    EXPECT_EQ(r.channels[1].unit, "");
    EXPECT_DOUBLE_EQ(r.get("hub_FL_Fz").values[2], 3.25e4);
    EXPECT_DOUBLE_EQ(r.sampleStep(), 0.0005);
}

TEST(TimeHistoryCsv, EmptyCellNamesLineAndColumn) {
    const auto p = writeTemp("empty.csv", "time_s,FL_az\n0,1\n0.0005,\n");
    const std::string msg = readError(p);
    EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("FL_az"), std::string::npos) << msg;
    EXPECT_NE(msg.find("empty cell"), std::string::npos) << msg;
}

TEST(TimeHistoryCsv, NanAndTextAreRejected) {
    EXPECT_NE(readError(writeTemp("nan.csv", "time_s,a\n0,1\n0.5,nan\n")).find("not finite"), std::string::npos);
    EXPECT_NE(readError(writeTemp("txt.csv", "time_s,a\n0,1\n0.5,abc\n")).find("not a number"), std::string::npos);
}

TEST(TimeHistoryCsv, TimeMustBeUniformAndIncreasing) {
    EXPECT_NE(readError(writeTemp("nonuni.csv", "time_s,a\n0,1\n1,1\n2.5,1\n")).find("non-uniform"),
              std::string::npos);
    EXPECT_NE(readError(writeTemp("back.csv", "time_s,a\n0,1\n1,1\n0.5,1\n")).find("not strictly increasing"),
              std::string::npos);
    EXPECT_NE(readError(writeTemp("first.csv", "t,a\n0,1\n1,1\n")).find("time_s"), std::string::npos);
}

TEST(TimeHistoryCsv, RowWithWrongCellCount) {
    const std::string msg = readError(writeTemp("cells.csv", "time_s,a,b\n0,1,2\n1,1\n"));
    EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected 3 cells"), std::string::npos) << msg;
}

TEST(TimeHistoryCsv, HeaderMustStartWithTimeAndNameEveryColumnOnce) {
    EXPECT_NE(readError(writeTemp("no_time.csv", "t,a\n0,1\n1,2\n")).find("line 1, column 1: first column must be \"time_s\""),
              std::string::npos);
    EXPECT_NE(readError(writeTemp("twice.csv", "time_s,a,a [N]\n0,1,2\n1,2,3\n")).find("line 1, column 3: duplicate column \"a\""),
              std::string::npos);
    EXPECT_NE(readError(writeTemp("unnamed.csv", "time_s,,b\n0,1,2\n1,2,3\n")).find("line 1, column 2: empty column name"),
              std::string::npos);
}

TEST(TimeHistoryCsv, OneRowOrAnEmptyLineInsideTheDataIsRejected) {
    EXPECT_NE(readError(writeTemp("one_row.csv", "time_s,a\n0,1\n")).find("fewer than two data rows"), std::string::npos);
    EXPECT_NE(readError(writeTemp("gap.csv", "time_s,a\n0,1\n\n1,2\n")).find("line 3, column 1: empty line"),
              std::string::npos);
}

#include "calibration/evaluation_cache.h"
#include "common/errors.h"
#include "tests/support/file_text.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace forkbench;

namespace {

HistoryRow makeRow(int stream, long step, double x0, double x1) {
    HistoryRow r;
    r.stream = stream;
    r.step = step;
    r.physical = {x0, x1};
    r.evaluation.ok = true;
    r.evaluation.objective = x0 * 0.1 + 1.0 / 3.0;
    r.evaluation.constraints = {-0.25, 0.1 / 7.0};
    r.evaluation.values = {19.86 + x0, 7.81, 3.785, 0.42};
    r.evaluation.steps = 1234;
    return r;
}

struct HistoryFile : testing::Test {
    std::string dir = testing_scratch::scratchDir("history");
    std::string path = dir + "/history.csv";
    std::vector<std::string> names{"contact.front.ground.K", "hub.rear.Ctz"};
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
};

}  // namespace

TEST_F(HistoryFile, ResumeAnswersFinishedEvaluationsBitForBit) {
    {
        EvaluationHistory h(path, names, false);
        h.append(makeRow(0, 0, 6e6, 1.7e5));
        h.append(makeRow(0, 1, 6e6 * 1.6487212707001282, 1.7e5 / 3.0));
    }
    EvaluationHistory h(path, names, true);
    EXPECT_EQ(h.resumedRows(), 2u);
    const auto row = h.find({6e6 * 1.6487212707001282, 1.7e5 / 3.0});
    ASSERT_TRUE(row.has_value());
    const HistoryRow expected = makeRow(0, 1, 6e6 * 1.6487212707001282, 1.7e5 / 3.0);
    EXPECT_EQ(row->step, 1);
    EXPECT_EQ(row->evaluation.objective, expected.evaluation.objective);  // exact, not near
    EXPECT_EQ(row->evaluation.constraints, expected.evaluation.constraints);
    EXPECT_EQ(row->evaluation.values.pk1_mps2, expected.evaluation.values.pk1_mps2);
    EXPECT_FALSE(h.find({6e6, 1.7e5 * (1 + 1e-15)}).has_value());
}

TEST_F(HistoryFile, TornLastLineIsDroppedOnResume) {
    {
        EvaluationHistory h(path, names, false);
        h.append(makeRow(0, 0, 1.0, 2.0));
    }
    {
        std::ofstream out(path, std::ios::app);
        out << "0,1,ok,0.5,1,-1";  // a kill in the middle of a write
    }
    EvaluationHistory h(path, names, true);
    EXPECT_EQ(h.resumedRows(), 1u);
    const std::string text = testing_files::readFileText(path);
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(text.find("0,1,ok,0.5,1,-1"), std::string::npos);
}

TEST_F(HistoryFile, OtherParametersOrMalformedRowsAreInputErrors) {
    {
        EvaluationHistory h(path, names, false);
        h.append(makeRow(0, 0, 1.0, 2.0));
    }
    try {
        EvaluationHistory h(path, {"hub.rear.Ctz"}, true);
        FAIL() << "a header for other parameters was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
    {
        std::ofstream out(path, std::ios::app);
        out << "0,1,ok,abc,1,-1,-1,nan,1,1,1,1,1,1,1,\n";
    }
    try {
        EvaluationHistory h(path, names, true);
        FAIL() << "a malformed row was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("objective"), std::string::npos) << e.what();
    }
}

TEST_F(HistoryFile, RewriteOrdersByStreamAndStepAndStartsAnewWithoutResume) {
    {
        EvaluationHistory h(path, names, false);
        h.append(makeRow(2, 0, 3.0, 3.0));
        h.append(makeRow(0, 1, 2.0, 2.0));
        h.append(makeRow(0, 0, 1.0, 1.0));
        HistoryRow failed = makeRow(1, 0, 4.0, 4.0);
        failed.evaluation.ok = false;
        failed.evaluation.failure = "integration failed at t = 1.2 s, step size collapsed";
        h.append(failed);
        h.rewriteSorted();
        std::istringstream lines(testing_files::readFileText(path));
        std::string line;
        std::getline(lines, line);
        EXPECT_EQ(line, h.header());
        std::vector<std::string> keys;
        while (std::getline(lines, line)) keys.push_back(line.substr(0, line.find(',', line.find(',') + 1)));
        EXPECT_EQ(keys, (std::vector<std::string>{"0,0", "0,1", "1,0", "2,0"}));
        EXPECT_NE(testing_files::readFileText(path).find("failed,"), std::string::npos);
        EXPECT_NE(testing_files::readFileText(path).find("step size collapsed"), std::string::npos);
    }
    EvaluationHistory fresh(path, names, false);
    EXPECT_EQ(fresh.size(), 0u);
    EXPECT_EQ(testing_files::readFileText(path), fresh.header() + "\n");
}

// A test.json whose record would not fit the memory budget is refused when it is read, with
// the figures (common/test_definition.h).
#include "common/errors.h"
#include "common/test_definition.h"

#include <gtest/gtest.h>

#include <string>

using namespace forkbench;

namespace {
std::string testJson(double recordLength_s, double sampleRate_hz) {
    return R"({"sample_rate_hz": )" + std::to_string(sampleRate_hz) + R"(, "lowpass_hz": 10, "speed_kmh": 11,
      "obstacle": {"shape": "trapezoid", "height_m": 0.033, "top_width_m": 0.1, "ramp_width_m": 0.05,
                   "x_position_m": 2},
      "record_length_s": )" + std::to_string(recordLength_s) + R"(, "front_impact_time_s": 1,
      "sensors": ["FL", "FR", "RL", "RR", "CH", "SE"]})";
}

std::string messageOf(const std::string& text) {
    try {
        readTestDefinitionText(text, "data/tests/huge");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(RecordMemoryBudget, ARecordBeyondTheBudgetIsRefusedWithTheFigures) {
    // 1e6 s at 2 kHz with 12 channels and time: 2e9 samples x 13 x 8 bytes = 2.08e11 bytes.
    const std::string msg = messageOf(testJson(1e6, 2000));
    EXPECT_NE(msg.find("data/tests/huge/test.json: record_length_s"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2.08e+11 bytes"), std::string::npos) << "the bytes needed: " << msg;
    EXPECT_NE(msg.find("1073741824 bytes (1 GiB)"), std::string::npos) << "the budget: " << msg;
    EXPECT_NE(msg.find("13 columns"), std::string::npos) << msg;
}

TEST(RecordMemoryBudget, AnAbsurdProductIsRefusedNotOverflowed) {
    const std::string msg = messageOf(testJson(1e300, 2000));
    EXPECT_NE(msg.find("more than the budget"), std::string::npos) << msg;
}

TEST(RecordMemoryBudget, RecordsWithinTheBudgetAreRead) {
    // 1 h at 2 kHz: 7.2e6 samples x 13 x 8 = 0.75 GB.
    EXPECT_EQ(messageOf(testJson(3600, 2000)), "");
    EXPECT_EQ(readTestDefinitionText(testJson(3600, 2000), "data/tests/huge").sampleCount(), 7200000u);
}

// CSV files saved by spreadsheets: a UTF-8 byte-order mark is accepted, a semicolon-separated
// export is named as such (loads/time_history.h).
#include "common/errors.h"
#include "loads/time_history.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace forkbench;

namespace {
std::string readError(const std::string& text) {
    std::istringstream in(text);
    try {
        readTimeHistoryCsv(in, "export.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(SpreadsheetCsv, AByteOrderMarkIsNoPartOfTheFirstColumn) {
    std::istringstream in("\xEF\xBB\xBFtime_s,FL_az\r\n0,1.5\r\n0.5,2\r\n");
    const TimeHistory h = readTimeHistoryCsv(in, "export.csv");
    ASSERT_EQ(h.channels.size(), 1u);
    EXPECT_EQ(h.channels[0].name, "FL_az");
    EXPECT_EQ(h.sampleCount(), 2u);
    EXPECT_DOUBLE_EQ(h.channels[0].values[1], 2.0);
}

TEST(SpreadsheetCsv, ASemicolonSeparatedExportIsNamedWithWhatIsExpected) {
    const std::string msg = readError("time_s;FL_az\n0;1,5\n0,5;2\n");
    EXPECT_NE(msg.find("export.csv: line 1, column 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("semicolon-separated"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expects commas between cells and decimal points"), std::string::npos) << msg;
    // With a byte-order mark too, and when only a later header cell holds one.
    EXPECT_NE(readError("\xEF\xBB\xBFtime_s;FL_az\n0;1\n").find("semicolon-separated"), std::string::npos);
    EXPECT_NE(readError("time_s,FL_az;FR_az\n0,1\n").find("column 2"), std::string::npos);
}

TEST(SpreadsheetCsv, OtherFirstColumnsAreStillReportedAsBefore) {
    const std::string msg = readError("t,FL_az\n0,1\n1,2\n");
    EXPECT_NE(msg.find("first column must be \"time_s\", got \"t\""), std::string::npos) << msg;
}

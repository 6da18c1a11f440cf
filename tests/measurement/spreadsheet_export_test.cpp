// A measured CSV saved by a spreadsheet as "CSV UTF-8" starts with a byte-order mark and is
// read like any other (measurement/measured_dataset.h).
#include "measurement/measured_dataset.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace forkbench;

TEST(SpreadsheetExport, AMeasuredCsvWithAByteOrderMarkIsAccepted) {
    TestDefinition test;
    test.folder = "data/tests/export";
    test.sample_rate_hz = 10;
    test.record_length_s = 0.3;
    test.sensors = {"FL"};
    std::istringstream in("\xEF\xBB\xBFtime_s,FL_ax,FL_az\r\n0,0.1,1\r\n0.1,0.2,2\r\n0.2,0.3,3\r\n");
    const TimeHistory h = readMeasuredCsv(in, "data/tests/export/average.csv", test);
    ASSERT_EQ(h.channels.size(), 2u);
    EXPECT_EQ(h.channels[0].name, "FL_ax");
    EXPECT_EQ(h.get("FL_az").values.back(), 3.0);
}

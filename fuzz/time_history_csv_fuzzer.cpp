// The CSV reader of time histories (loads/time_history.h) on arbitrary text.
#include "expected_errors.h"
#include "loads/time_history.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(forkbench::fuzzing::inputText(data, size));
    forkbench::fuzzing::parseAllowingInputErrors([&] { forkbench::readTimeHistoryCsv(in, "fuzz.csv"); });
    return 0;
}

// A measured acceleration CSV (calibration/measured_dataset.h) on arbitrary text, checked
// against a small test.json: sensors FL and CH, 4 samples at 1 kHz, channels declared.
#include "measurement/measured_dataset.h"
#include "expected_errors.h"

#include <sstream>

namespace {
const char* const kTestJson = R"({
  "sample_rate_hz": 1000, "lowpass_hz": 100, "speed_kmh": 11,
  "obstacle": {"shape": "trapezoid", "height_m": 0.033, "top_width_m": 0.2, "ramp_width_m": 0.05,
               "x_position_m": 2.45},
  "front_impact_time_s": 0.001, "record_length_s": 0.004, "sensors": ["FL", "CH"],
  "channels": ["FL_ax", "FL_az", "CH_ax", "CH_ay", "CH_az"]
})";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const forkbench::TestDefinition test = forkbench::readTestDefinitionText(kTestJson, "fuzz-dataset");
    std::istringstream in(forkbench::fuzzing::inputText(data, size));
    forkbench::fuzzing::parseAllowingInputErrors(
        [&] { forkbench::readMeasuredCsv(in, "fuzz-dataset/average.csv", test); });
    return 0;
}

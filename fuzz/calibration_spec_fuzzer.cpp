// The calibration spec reader (calibration/calibration_spec.h) on arbitrary text.
#include "calibration/calibration_spec.h"
#include "expected_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = forkbench::fuzzing::inputText(data, size);
    forkbench::fuzzing::parseAllowingInputErrors([&] { forkbench::readCalibrationSpecText(text, "spec.json"); });
    return 0;
}

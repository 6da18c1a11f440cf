// The vehicle file reader (bench/vehicle_spec.h) on arbitrary entry-file text. Subsystem
// files and meshes it names are looked up beside a path that does not exist, so they fail
// as missing files; the seeds have every section inline.
#include "bench/vehicle_spec.h"
#include "expected_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = forkbench::fuzzing::inputText(data, size);
    forkbench::fuzzing::parseAllowingInputErrors(
        [&] { forkbench::readVehicleSpecText(text, "fuzz-input-folder/vehicle.json"); });
    return 0;
}

// The test.json reader (common/test_definition.h) on arbitrary text.
#include "common/test_definition.h"
#include "expected_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = forkbench::fuzzing::inputText(data, size);
    forkbench::fuzzing::parseAllowingInputErrors([&] { forkbench::readTestDefinitionText(text, "fuzz-dataset"); });
    return 0;
}

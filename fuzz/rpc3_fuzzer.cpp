// An RPC III time history (loads/rpc3.h) on arbitrary bytes: the header, its keywords and
// sizes, and the data groups they describe. Measured datasets read run_NN.rsp files with it.
#include "loads/rpc3.h"
#include "expected_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes = forkbench::fuzzing::inputText(data, size);
    forkbench::fuzzing::parseAllowingInputErrors([&] { forkbench::decodeRpc3Record(bytes, "fuzz-dataset/runs/run_01.rsp"); });
    return 0;
}

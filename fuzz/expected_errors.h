#pragma once
/// What a parser may do with any input: return, or throw one of forkbench's own errors
/// (common/errors.h), which the commands turn into exit codes 2 and 1. Anything else that
/// escapes (another exception, a crash, a sanitizer report, a hang) is a finding.
#include "common/errors.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace forkbench::fuzzing {

inline std::string inputText(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

template <class Parse>
void parseAllowingInputErrors(Parse parse) {
    try {
        parse();
    } catch (const InputError&) {
    } catch (const ComputationError&) {
    }
}

}  // namespace forkbench::fuzzing

#pragma once
/// What an input check says: the tests of the readers' messages.
#include "common/errors.h"

#include <functional>
#include <string>

namespace forkbench::testing_errors {

/// The InputError message `f` throws, or "" when it throws none.
inline std::string inputErrorMessage(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace forkbench::testing_errors

#pragma once
/// Error types shared by every forkbench module.
///
/// The command line maps them onto the exit codes of docs/interface.md:
/// InputError -> 2 (bad usage or bad input), ComputationError -> 1 (the computation failed).
#include <stdexcept>
#include <string>

namespace forkbench {

/// A caller's input is wrong: a file, a field or a value. The message names the file,
/// the field (or line and column) and the value, and says what was expected.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A computation failed: a diverged integration, an infeasible calibration, a
/// non-converged equilibrium. The message says when (simulated time) and why.
class ComputationError : public std::runtime_error {
public:
    explicit ComputationError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace forkbench

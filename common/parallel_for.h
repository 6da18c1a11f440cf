#pragma once
/// The one thread pool of forkbench: independent simulations (Jacobian columns, optimiser
/// starts, diagnosis candidates, cache misses) spread over --jobs threads. Indices are handed
/// out in increasing order to whichever thread is free; the caller's thread works too. Each
/// call's result belongs to its index, so callers that store results by index get the same
/// output whatever the number of threads.
#include <cstddef>
#include <exception>
#include <functional>
#include <vector>

namespace forkbench {

/// Calls fn(i) for every i in [0, n) on up to `jobs` threads (at least one) and returns, by
/// index, the exception each call let escape (null where none). Never throws itself.
std::vector<std::exception_ptr> parallelForEach(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn);

/// As parallelForEach, then rethrows the exception of the lowest failed index (deterministic
/// whatever the scheduling), once every call has finished.
void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn);

}  // namespace forkbench

#include "common/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace forkbench {

std::vector<std::exception_ptr> parallelForEach(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn) {
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                fn(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    const std::size_t wanted = static_cast<std::size_t>(std::max(jobs, 1));
    const std::size_t threads = std::min(wanted, std::max<std::size_t>(n, 1));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    return errors;
}

void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn) {
    for (const auto& e : parallelForEach(n, jobs, fn))
        if (e) std::rethrow_exception(e);
}

}  // namespace forkbench

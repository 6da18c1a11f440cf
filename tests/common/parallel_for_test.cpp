// The one thread pool (common/parallel_for.h): every index once, errors by index, and the
// lowest failed index rethrown whatever the scheduling.
#include "common/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace forkbench {
namespace {

TEST(ParallelFor, CallsEveryIndexExactlyOnce) {
    for (int jobs : {1, 2, 8})
        for (std::size_t n : {0u, 1u, 5u, 100u}) {
            std::vector<std::atomic<int>> calls(n);
            for (auto& c : calls) c = 0;  // std::atomic's default constructor leaves it unset before C++20
            parallelFor(n, jobs, [&](std::size_t i) { ++calls[i]; });
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_EQ(calls[i].load(), 1) << "n " << n << " jobs " << jobs << " i " << i;
        }
}

TEST(ParallelFor, NonPositiveJobsRunOnTheCallersThread) {
    int sum = 0;  // unsynchronised on purpose: one thread only
    parallelFor(10, 0, [&](std::size_t i) { sum += static_cast<int>(i); });
    EXPECT_EQ(sum, 45);
}

TEST(ParallelFor, EachErrorStaysWithItsIndexAndTheOthersStillRun) {
    std::atomic<int> finished{0};
    const auto errors = parallelForEach(10, 4, [&](std::size_t i) {
        if (i == 3 || i == 7) throw std::runtime_error(std::to_string(i));
        ++finished;
    });
    ASSERT_EQ(errors.size(), 10u);
    EXPECT_EQ(finished.load(), 8);
    for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(static_cast<bool>(errors[i]), i == 3 || i == 7) << i;
}

TEST(ParallelFor, RethrowsTheLowestFailedIndex) {
    for (int repeat = 0; repeat < 20; ++repeat) {
        try {
            parallelFor(50, 4, [](std::size_t i) {
                if (i % 7 == 5) throw std::runtime_error(std::to_string(i));  // 5, 12, 19, ...
            });
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "5");
        }
    }
}

}  // namespace
}  // namespace forkbench

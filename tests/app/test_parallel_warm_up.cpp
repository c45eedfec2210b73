// ParallelWarmUp: oneTBB started from a helper thread, joined before (or
// when) the command's loops need it, and the command's thread limit kept.
#include "app/parallel_warm_up.h"

#include <atomic>
#include <cstddef>
#include <mutex>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace hexray {
namespace {

std::size_t sum_to(std::size_t n) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(1, n + 1), std::size_t{0},
        [](const tbb::blocked_range<std::size_t>& r, std::size_t s) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) s += i;
            return s;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
}

TEST(ParallelWarmUp, UnwantedStartsNoHelper) {
    ParallelWarmUp warm_up(false);
    EXPECT_FALSE(warm_up.started());
    warm_up.wait();  // nothing to wait for
    EXPECT_EQ(sum_to(1000), 500500U);
}

TEST(ParallelWarmUp, LoopsAfterTheWarmUpGiveTheirResults) {
    ParallelWarmUp warm_up(true);
    EXPECT_TRUE(warm_up.started());
    warm_up.wait();
    warm_up.wait();  // twice is harmless
    EXPECT_EQ(sum_to(100000), 5000050000U);
}

// A helper still running when the object goes (an input error thrown while
// reading) is joined, not left to std::thread's destructor, which would
// end the process.
TEST(ParallelWarmUp, GoingOutOfScopeWithoutWaitJoinsTheHelper) {
    { ParallelWarmUp warm_up(true); }
    EXPECT_EQ(sum_to(1000), 500500U);
}

TEST(ParallelWarmUp, TheCommandsThreadLimitHolds) {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    ParallelWarmUp warm_up(true);
    warm_up.wait();
    std::mutex m;
    std::set<std::thread::id> threads;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, 64, 1), [&](const tbb::blocked_range<std::size_t>&) {
        const std::lock_guard lock(m);
        threads.insert(std::this_thread::get_id());
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    EXPECT_EQ(threads.size(), 1U);
}

}  // namespace
}  // namespace hexray

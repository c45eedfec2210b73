// app/thread_limit.h: `--threads N` holds for every parallel loop a command
// runs, the pool's early start included.

#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include <tbb/parallel_for.h>

#include "app/thread_limit.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

std::size_t threads_in_a_slow_loop() {
    std::mutex m;
    std::set<std::thread::id> seen;
    tbb::parallel_for(0, 64, [&](int) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        std::lock_guard lock(m);
        seen.insert(std::this_thread::get_id());
    });
    return seen.size();
}

TEST(ThreadLimit, OneThreadStaysOneAfterThePoolIsStarted) {
    const auto limit = limit_threads(1);
    start_thread_pool();
    for (int round = 0; round < 5; ++round) EXPECT_EQ(threads_in_a_slow_loop(), 1u) << round;
}

TEST(ThreadLimit, NoLimitIsEveryCore) {
    EXPECT_EQ(limit_threads(std::nullopt), nullptr);
}

}  // namespace
}  // namespace hexray

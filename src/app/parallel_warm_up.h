#pragma once
// oneTBB starts on its first parallel loop, and that start is serial and
// slow (measured ~3 ms of a resample of the blunt fin: loading its
// allocator library, searching ~45 paths for an optional one, reading
// /proc, creating the worker thread). A command that first reads its input
// on one thread can start oneTBB meanwhile, on a helper thread and so on
// another core, and find the workers ready when its first loop comes.

#include <thread>

namespace hexray {

class ParallelWarmUp {
public:
    /// Starts oneTBB from a helper thread; nothing where `wanted` is false
    /// (one thread asked for: no worker to start, no helper either).
    /// Construct it after the command's thread limit (thread_limit.h), so
    /// oneTBB starts under it.
    explicit ParallelWarmUp(bool wanted);
    ParallelWarmUp(const ParallelWarmUp&) = delete;
    ParallelWarmUp& operator=(const ParallelWarmUp&) = delete;
    /// Waits for the helper.
    ~ParallelWarmUp();

    /// Waits for the helper (before the first parallel loop: then its
    /// start-up is over, not half-way when the loop wants the workers).
    void wait();

    /// Whether a helper was started (false where unwanted, or where no
    /// thread could be made: then oneTBB starts in the first loop).
    bool started() const { return started_; }

private:
    bool started_ = false;
    std::thread helper_;
};

}  // namespace hexray

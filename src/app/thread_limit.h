#pragma once
// The `--threads N` option every parallel command takes: oneTBB's global
// limit on parallelism, held for as long as the returned object lives.

#include <cstddef>
#include <memory>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace hexray {

/// No limit (oneTBB's default: every core) when `threads` is empty.
inline std::unique_ptr<tbb::global_control> limit_threads(std::optional<int> threads) {
    if (!threads) return nullptr;
    return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                 static_cast<std::size_t>(*threads));
}

/// Starts oneTBB's pool now, within the limit in force: its first parallel
/// work loads libtbbmalloc, searches some 45 paths for libirml and creates
/// the workers (~3 ms here), which a command would rather not pay inside a
/// timed phase. An empty loop, not an enqueued task: oneTBB gives an
/// enqueued task a worker whatever the limit, and that worker then joined a
/// `--threads 1` frame.
inline void start_thread_pool() {
    tbb::parallel_for(0, 2, [](int) {});
}

}  // namespace hexray

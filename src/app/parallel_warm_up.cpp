#include "app/parallel_warm_up.h"

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexray {

ParallelWarmUp::ParallelWarmUp(bool wanted) {
    if (!wanted) return;
    try {
        // Two pieces, so that one is offered to a worker: oneTBB's start
        // (its market, its allocator, a worker thread) happens here.
        helper_ = std::thread([] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, 2, 1), [](const tbb::blocked_range<std::size_t>&) {});
        });
        started_ = true;
    } catch (...) {
        // No thread to be had: oneTBB starts in the first loop, as without this.
    }
}

ParallelWarmUp::~ParallelWarmUp() { wait(); }

void ParallelWarmUp::wait() {
    if (helper_.joinable()) helper_.join();
}

}  // namespace hexray

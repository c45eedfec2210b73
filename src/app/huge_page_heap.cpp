#include "app/huge_page_heap.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace hexray {

bool prepare_heap_for_large_arrays(std::size_t bytes) {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    // glibc's largest mmap threshold: arrays up to 32 MiB come from the heap
    // rather than a fresh mapping each (and each free would unmap it).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, static_cast<int>((std::size_t{1} << 31) - 1));  // freed memory stays for reuse
    mallopt(M_TOP_PAD, static_cast<int>(bytes));  // the next growth reserves `bytes` beyond its request
    // One small allocation past the free space grows the heap by the pad;
    // the pages are only reserved, never touched here.
    void* grow = std::malloc(std::size_t{1} << 20);
    if (!grow) return false;
    const auto lo = (reinterpret_cast<std::uintptr_t>(grow) + kHugePage - 1) & ~(kHugePage - 1);
    const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
    const bool advised = hi > lo && madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) == 0;
    std::free(grow);
    return advised;
#else
    (void)bytes;
    return false;
#endif
}

}  // namespace hexray

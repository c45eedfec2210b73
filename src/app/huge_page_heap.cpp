#include "app/huge_page_heap.h"

#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace hexray {

namespace {
// Holds the heap below the advised range for the rest of the process (its
// pages are never touched past malloc's own header); kept here, reachable,
// so that leak checkers do not count it.
void* heap_below_advice = nullptr;
}  // namespace

HugePageRange prepare_heap_for_large_arrays(std::size_t bytes) {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    // glibc's largest mmap threshold: arrays up to 32 MiB come from the heap
    // rather than a fresh mapping each (and each free would unmap it).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, static_cast<int>((std::size_t{1} << 31) - 1));  // freed memory stays for reuse
    mallopt(M_TOP_PAD, static_cast<int>(bytes));  // the next growth reserves `bytes` beyond its request
    // One small allocation past the free space grows the heap by the pad;
    // the pages are only reserved, never touched here.
    constexpr std::size_t kGrow = std::size_t{1} << 20;
    constexpr std::uintptr_t kChunkHeader = 2 * sizeof(std::size_t);  // glibc's, on 64-bit
    void* grow = std::malloc(kGrow);
    if (!grow) return {};
    const auto start = reinterpret_cast<std::uintptr_t>(grow);
    // malloc wrote the free top's header just past `grow`'s bytes, before
    // any advice: its 2 MiB piece is in 4 KiB pages for good, so the advice
    // starts at the next piece.
    const std::uintptr_t touched = start + kGrow + 2 * kChunkHeader;
    HugePageRange range{(touched + kHugePage - 1) & ~(kHugePage - 1),
                        reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1)};
    if (range.empty() || madvise(reinterpret_cast<void*>(range.begin), range.end - range.begin, MADV_HUGEPAGE) != 0)
        range = {};
    std::free(grow);  // back into the heap's free top, where the next arrays start
    // Those would start at `start`, below the advice, and fill up to 3 MiB
    // in 4 KiB pages (~500 faults a 2 MiB): one allocation takes that piece,
    // so the next one's bytes begin at range.begin (each chunk's header lies
    // just ahead of its bytes).
    if (!range.empty() && !heap_below_advice && range.begin - start > 2 * kChunkHeader)
        heap_below_advice = std::malloc(range.begin - start - kChunkHeader);
    return range;
#else
    (void)bytes;
    return {};
#endif
}

}  // namespace hexray

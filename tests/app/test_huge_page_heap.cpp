#include "app/huge_page_heap.h"

#include <cstdint>
#include <cstdlib>

#include <vector>

#include <gtest/gtest.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hexray {
namespace {

// The heap's next large arrays must start inside the advised range: before,
// they started up to 2 MiB below it and the whole piece was faulted in
// 4 KiB pages (~500 page faults in a blunt-fin splat).
TEST(HugePageHeap, NextLargeArraysStartInsideTheAdvisedRange) {
    const HugePageRange range = prepare_heap_for_large_arrays(std::size_t{64} << 20);
    if (range.empty())
        GTEST_SKIP() << "no heap advised here: no transparent huge pages, not Linux, or not glibc's heap (under ASan)";
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    EXPECT_EQ(range.begin % kHugePage, 0U);
    EXPECT_EQ(range.end % kHugePage, 0U);
    EXPECT_GE(range.end - range.begin, std::uintptr_t{32} << 20);
#if defined(__linux__)
    // Nothing of the advised range may be touched yet: one 4 KiB page in
    // use keeps its whole 2 MiB piece out of huge pages (malloc's header of
    // the free top landed there in half of all runs, by the heap's random
    // start, and ~500 page faults followed).
    std::vector<unsigned char> resident(kHugePage / 4096);
    ASSERT_EQ(mincore(reinterpret_cast<void*>(range.begin), kHugePage, resident.data()), 0);
    for (std::size_t page = 0; page < resident.size(); ++page) EXPECT_EQ(resident[page] & 1, 0) << "page " << page;
#endif
    void* array = std::malloc(std::size_t{4} << 20);
    ASSERT_NE(array, nullptr);
    const auto at = reinterpret_cast<std::uintptr_t>(array);
    EXPECT_GE(at, range.begin);
    EXPECT_LT(at, range.begin + kHugePage);  // right at its start: nothing of the advice left unused
    std::free(array);
}

}  // namespace
}  // namespace hexray

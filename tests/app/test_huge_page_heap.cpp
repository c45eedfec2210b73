#include "app/huge_page_heap.h"

#include <cstdint>
#include <cstdlib>

#include <gtest/gtest.h>

namespace hexray {
namespace {

// The heap's next large arrays must start inside the advised range: before,
// they started up to 2 MiB below it and the whole piece was faulted in
// 4 KiB pages (~500 page faults in a blunt-fin splat).
TEST(HugePageHeap, NextLargeArraysStartInsideTheAdvisedRange) {
    const HugePageRange range = prepare_heap_for_large_arrays(std::size_t{64} << 20);
    if (range.empty()) GTEST_SKIP() << "no transparent huge pages here (or not Linux with glibc)";
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    EXPECT_EQ(range.begin % kHugePage, 0U);
    EXPECT_EQ(range.end % kHugePage, 0U);
    EXPECT_GE(range.end - range.begin, std::uintptr_t{32} << 20);
    void* array = std::malloc(std::size_t{4} << 20);
    ASSERT_NE(array, nullptr);
    const auto at = reinterpret_cast<std::uintptr_t>(array);
    EXPECT_GE(at, range.begin);
    EXPECT_LT(at, range.begin + kHugePage);  // right at its start: nothing of the advice left unused
    std::free(array);
}

}  // namespace
}  // namespace hexray

#pragma once
// Size arithmetic on untrusted header values: a result too large for 64 bits
// becomes UINT64_MAX, which is larger than any file, so comparing it with a
// file size still gives the right answer and nothing wraps around.

#include <cstdint>
#include <limits>

namespace hexray::plot3d {

inline constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

inline std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > kSaturated - b ? kSaturated : a + b;
}

inline std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b) {
    if (a == 0 || b == 0) return 0;
    return a > kSaturated / b ? kSaturated : a * b;
}

}  // namespace hexray::plot3d

// empty_block_radii: the two-pass transform against brute force.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "grid/empty_block_radii.h"

namespace hexray {
namespace {

TEST(EmptyBlockRadii, IsTheChessboardDistanceToTheNearestShownBlock) {
    const std::array<std::size_t, 3> along{7, 5, 6};
    const std::size_t n = along[0] * along[1] * along[2];
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::vector<std::uint8_t> hidden(n, 1);
        unsigned state = seed;
        for (std::size_t b = 0; b < n; ++b) {
            state = state * 1103515245u + 12345u;
            hidden[b] = ((state >> 16) % 23) != 0;  // about one block in 23 shows
        }
        const auto radii = empty_block_radii(hidden, along);
        for (std::size_t b = 0; b < n; ++b) {
            const long x = static_cast<long>(b % along[0]), y = static_cast<long>((b / along[0]) % along[1]),
                       z = static_cast<long>(b / (along[0] * along[1]));
            long nearest = 255;
            for (std::size_t s = 0; s < n; ++s) {
                if (hidden[s]) continue;
                const long sx = static_cast<long>(s % along[0]), sy = static_cast<long>((s / along[0]) % along[1]),
                           sz = static_cast<long>(s / (along[0] * along[1]));
                nearest = std::min(nearest, std::max({std::labs(sx - x), std::labs(sy - y), std::labs(sz - z)}));
            }
            ASSERT_EQ(radii[b], nearest) << "seed " << seed << " block " << b;
        }
    }
}

TEST(EmptyBlockRadii, AllHiddenIsFarEverywhere) {
    const auto radii = empty_block_radii(std::vector<std::uint8_t>(8, 1), {2, 2, 2});
    for (const auto r : radii) EXPECT_EQ(r, 255);
}

}  // namespace
}  // namespace hexray

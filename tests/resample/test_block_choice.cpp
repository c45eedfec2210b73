// resample/block_choice: which blocks a resample draws on, carved how.

#include <gtest/gtest.h>

#include "core/error.h"
#include "resample/block_choice.h"

namespace hexray {
namespace {

CurvilinearGrid unit_block(GridDims d, double x0) {
    std::vector<glm::dvec3> points;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) points.emplace_back(x0 + double(i), double(j), double(k));
    return CurvilinearGrid(d, points);
}

TEST(BlockChoice, AllBlocksInFileOrderByDefault) {
    const std::vector<CurvilinearGrid> grids{unit_block({3, 3, 3}, 0.0), unit_block({4, 3, 3}, 1.0)};
    const auto blocks = choose_blocks(grids, std::nullopt, std::nullopt);
    ASSERT_EQ(blocks.size(), 2u);
    EXPECT_EQ(blocks[0].grid, &grids[0]);
    EXPECT_EQ(blocks[1].grid, &grids[1]);
    EXPECT_FALSE(blocks[0].carve);
    EXPECT_THROW(own_dims(blocks), InputError);  // --scale has no one node count to multiply
}

TEST(BlockChoice, BlockNPicksOneAndCarvesIt) {
    const std::vector<CurvilinearGrid> grids{unit_block({3, 3, 3}, 0.0), unit_block({5, 3, 3}, 1.0)};
    NodeRanges carve;
    carve.axes[0] = std::array<std::size_t, 2>{1, 3};
    const auto blocks = choose_blocks(grids, 1, carve);
    ASSERT_EQ(blocks.size(), 1u);
    EXPECT_EQ(blocks[0].grid, &grids[1]);
    ASSERT_TRUE(blocks[0].carve);
    EXPECT_EQ(blocks[0].carve->i0, 1u);
    EXPECT_EQ(blocks[0].carve->i1, 3u);
    EXPECT_EQ(own_dims(blocks), (GridDims{3, 3, 3}));
}

TEST(BlockChoice, BadBlockIndexAndCarvingSeveralBlocksAreRefused) {
    const std::vector<CurvilinearGrid> grids{unit_block({3, 3, 3}, 0.0), unit_block({3, 3, 3}, 1.0)};
    EXPECT_THROW(choose_blocks(grids, 2, std::nullopt), InputError);
    NodeRanges carve;
    carve.axes[0] = std::array<std::size_t, 2>{0, 1};
    EXPECT_THROW(choose_blocks(grids, std::nullopt, carve), InputError);
    const std::vector<CurvilinearGrid> one{unit_block({3, 3, 3}, 0.0)};
    EXPECT_EQ(choose_blocks(one, std::nullopt, carve).size(), 1u);  // a single block needs no --block
}

}  // namespace
}  // namespace hexray

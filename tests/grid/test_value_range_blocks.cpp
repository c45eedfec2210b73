#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "grid/value_range_blocks.h"

namespace hexray {
namespace {

std::size_t cells_along(std::size_t nodes) { return nodes > 1 ? nodes - 1 : 1; }

// Brute force: block (a, b, c) covers cells [a·n, (a+1)·n) per axis, so the
// nodes [a·n, (a+1)·n] (clipped to the grid) — a node on a block boundary
// belongs to both blocks.
struct Brute {
    float min = std::numeric_limits<float>::infinity();
    float max = -std::numeric_limits<float>::infinity();
    bool any = false;
};

Brute brute_force(const RectilinearGrid& grid, const NamedField& field, std::size_t n, std::size_t a,
                  std::size_t b, std::size_t c) {
    const GridDims d = grid.dims();
    Brute r;
    for (std::size_t k = c * n; k <= std::min((c + 1) * n, d.nz - 1); ++k)
        for (std::size_t j = b * n; j <= std::min((b + 1) * n, d.ny - 1); ++j)
            for (std::size_t i = a * n; i <= std::min((a + 1) * n, d.nx - 1); ++i) {
                const std::size_t node = grid.node_index(i, j, k);
                if (!grid.is_valid(node)) continue;
                r.any = true;
                r.min = std::min(r.min, field.values[node]);
                r.max = std::max(r.max, field.values[node]);
            }
    return r;
}

void check_against_brute_force(const RectilinearGrid& grid, const NamedField& field, std::size_t n) {
    const ValueRangeBlocks blocks(grid, field, n);
    const GridDims d = grid.dims();
    const std::size_t cx = cells_along(d.nx), cy = cells_along(d.ny), cz = cells_along(d.nz);
    const std::size_t bx = (cx + n - 1) / n, by = (cy + n - 1) / n, bz = (cz + n - 1) / n;
    ASSERT_EQ(blocks.block_count(), bx * by * bz) << d.nx << "x" << d.ny << "x" << d.nz << " by " << n;
    std::vector<bool> seen(blocks.block_count(), false);
    for (std::size_t k = 0; k < cz; ++k)
        for (std::size_t j = 0; j < cy; ++j)
            for (std::size_t i = 0; i < cx; ++i) {
                const std::size_t block = blocks.block_of(i, j, k);
                ASSERT_LT(block, blocks.block_count());
                // Every cell of a block maps to one index, and different blocks to different ones.
                EXPECT_EQ(block, blocks.block_of(i / n * n, j / n * n, k / n * n));
                if (seen[block]) continue;
                seen[block] = true;
                const Brute want = brute_force(grid, field, n, i / n, j / n, k / n);
                const ValueRange& got = blocks.range(block);
                if (want.any) {
                    EXPECT_EQ(got.min, want.min)
                        << "block at cell " << i << "," << j << "," << k << " by " << n;
                    EXPECT_EQ(got.max, want.max)
                        << "block at cell " << i << "," << j << "," << k << " by " << n;
                } else {
                    // Nothing but empty nodes: an empty range, min above max.
                    EXPECT_GT(got.min, got.max) << "block at cell " << i << "," << j << "," << k;
                }
            }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), static_cast<long>(blocks.block_count()));
}

NamedField& random_field(RectilinearGrid& grid, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-100.0f, 100.0f);
    std::vector<float> values(grid.node_count());
    for (float& v : values) v = u(rng);
    return grid.add_field("v", std::move(values));
}

TEST(ValueRangeBlocks, RangesEqualBruteForceOverEachBlocksNodes) {
    for (GridDims d : {GridDims{9, 9, 9}, GridDims{17, 5, 3}, GridDims{10, 7, 12}}) {
        auto grid = RectilinearGrid::uniform(d, glm::dvec3(0.0), glm::dvec3(1.0));
        const NamedField& f = random_field(grid, 1);
        for (std::size_t n : {1, 2, 3, 4, 8}) check_against_brute_force(grid, f, n);
    }
}

TEST(ValueRangeBlocks, OddSizesAndPartialBlocks) {
    // Cell counts that blocks do not divide, single-plane axes, one cell.
    for (GridDims d : {GridDims{2, 2, 2}, GridDims{3, 1, 1}, GridDims{1, 6, 1}, GridDims{1, 1, 1},
                       GridDims{12, 2, 7}, GridDims{5, 11, 1}, GridDims{20, 3, 4}}) {
        auto grid = RectilinearGrid::uniform(d, glm::dvec3(0.0), glm::dvec3(0.5));
        const NamedField& f = random_field(grid, static_cast<unsigned>(d.nx * 100 + d.ny * 10 + d.nz));
        for (std::size_t n : {1, 3, 4, 5, 8, 32}) check_against_brute_force(grid, f, n);
    }
}

TEST(ValueRangeBlocks, SharedBoundaryNodesCountInBothBlocks) {
    // 9 nodes along x, blocks of 4 cells: node 4 is the boundary of blocks 0
    // and 1. Put the only extreme values there.
    auto grid = RectilinearGrid::uniform({9, 2, 2}, glm::dvec3(0.0), glm::dvec3(1.0));
    std::vector<float> values(grid.node_count(), 1.0f);
    values[grid.node_index(4, 0, 0)] = -5.0f;
    values[grid.node_index(4, 1, 1)] = 7.0f;
    values[grid.node_index(8, 1, 0)] = 9.0f;  // the last node: the last block only
    const NamedField& f = grid.add_field("v", values);
    const ValueRangeBlocks blocks(grid, f, 4);
    ASSERT_EQ(blocks.block_count(), 2u);
    const ValueRange& first = blocks.range(blocks.block_of(0, 0, 0));
    const ValueRange& second = blocks.range(blocks.block_of(7, 0, 0));
    EXPECT_EQ(first.min, -5.0f);
    EXPECT_EQ(first.max, 7.0f);
    EXPECT_EQ(second.min, -5.0f);
    EXPECT_EQ(second.max, 9.0f);
    EXPECT_NE(blocks.block_of(3, 0, 0), blocks.block_of(4, 0, 0));
    EXPECT_EQ(blocks.block_of(3, 0, 0), blocks.block_of(0, 0, 0));
}

TEST(ValueRangeBlocks, EmptyNodesAreLeftOut) {
    auto grid = RectilinearGrid::uniform({13, 6, 5}, glm::dvec3(0.0), glm::dvec3(1.0));
    NamedField& f = random_field(grid, 9);
    std::mt19937 rng(4);
    std::bernoulli_distribution empty(0.3);
    for (std::size_t node = 0; node < grid.node_count(); ++node)
        if (empty(rng)) {
            grid.set_valid(node, false);
            // Flag values an empty node might hold in a file: none may reach a range.
            f.values[node] = node % 2 ? 1e30f : -1e30f;
        }
    for (std::size_t n : {1, 2, 3, 4, 8}) check_against_brute_force(grid, f, n);
    // NaN in an empty node is left out too.
    for (std::size_t node = 0; node < grid.node_count(); ++node)
        if (!grid.is_valid(node)) f.values[node] = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t n : {2, 4}) check_against_brute_force(grid, f, n);
}

TEST(ValueRangeBlocks, BlockOfOnlyEmptyNodesHasAnEmptyRange) {
    auto grid = RectilinearGrid::uniform({9, 3, 3}, glm::dvec3(0.0), glm::dvec3(1.0));
    std::vector<float> values(grid.node_count(), 2.0f);
    const NamedField& f = grid.add_field("v", values);
    // Empty every node of the second x block (nodes 4..8), the shared node 4 included.
    for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t j = 0; j < 3; ++j)
            for (std::size_t i = 4; i < 9; ++i) grid.set_valid(grid.node_index(i, j, k), false);
    const ValueRangeBlocks blocks(grid, f, 4);
    const ValueRange& first = blocks.range(blocks.block_of(0, 0, 0));
    const ValueRange& second = blocks.range(blocks.block_of(5, 0, 0));
    EXPECT_EQ(first.min, 2.0f);
    EXPECT_EQ(first.max, 2.0f);
    EXPECT_GT(second.min, second.max);  // the renderer reads min > max as "nothing here"
}

}  // namespace
}  // namespace hexray

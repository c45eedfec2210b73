#pragma once
// A coarse grid of blocks of cells, each knowing the range of a field over
// its nodes: a renderer can tell that a whole block maps to zero opacity
// without interpolating inside it (empty-space skipping).

#include <array>
#include <vector>

#include "grid/rectilinear_grid.h"

namespace hexray {

struct ValueRange {
    float min = 0.0f;
    float max = 0.0f;
};

class ValueRangeBlocks {
public:
    /// Blocks of `cells_per_block`³ cells; empty nodes are left out of the ranges.
    ValueRangeBlocks(const RectilinearGrid& grid, const NamedField& field, std::size_t cells_per_block = 8);

    /// The block holding cell (i, j, k).
    std::size_t block_of(std::size_t i, std::size_t j, std::size_t k) const;
    const ValueRange& range(std::size_t block) const { return ranges_[block]; }
    std::size_t block_count() const { return ranges_.size(); }
    std::size_t cells_per_block() const { return cells_per_block_; }
    /// Blocks along x, y and z: block (a, b, c) is a + bx·(b + by·c).
    std::array<std::size_t, 3> blocks_along() const { return {bx_, by_, bz_}; }

private:
    std::size_t cells_per_block_;
    std::size_t bx_, by_, bz_;
    std::vector<ValueRange> ranges_;
};

}  // namespace hexray

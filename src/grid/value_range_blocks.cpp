#include "grid/value_range_blocks.h"

#include <algorithm>
#include <limits>

namespace hexray {
namespace {
std::size_t cells_along(std::size_t nodes) { return nodes > 1 ? nodes - 1 : 1; }
}  // namespace

ValueRangeBlocks::ValueRangeBlocks(const RectilinearGrid& grid, const NamedField& field, std::size_t cells_per_block)
    : cells_per_block_(std::max<std::size_t>(1, cells_per_block)) {
    const GridDims d = grid.dims();
    bx_ = (cells_along(d.nx) + cells_per_block_ - 1) / cells_per_block_;
    by_ = (cells_along(d.ny) + cells_per_block_ - 1) / cells_per_block_;
    bz_ = (cells_along(d.nz) + cells_per_block_ - 1) / cells_per_block_;
    ranges_.assign(bx_ * by_ * bz_, ValueRange{std::numeric_limits<float>::infinity(),
                                               -std::numeric_limits<float>::infinity()});
    // A node on a block's boundary belongs to every block that touches it.
    auto blocks_of = [&](std::size_t node, std::size_t blocks) {
        const std::size_t b = node / cells_per_block_;
        const std::size_t first = (node % cells_per_block_ == 0 && b > 0) ? b - 1 : b;
        return std::pair{first, std::min(b, blocks - 1)};
    };
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const std::size_t node = grid.node_index(i, j, k);
                if (!grid.is_valid(node)) continue;
                const float v = field.values[node];
                const auto [i0, i1] = blocks_of(i, bx_);
                const auto [j0, j1] = blocks_of(j, by_);
                const auto [k0, k1] = blocks_of(k, bz_);
                for (std::size_t c = k0; c <= k1; ++c)
                    for (std::size_t b = j0; b <= j1; ++b)
                        for (std::size_t a = i0; a <= i1; ++a) {
                            ValueRange& r = ranges_[a + bx_ * (b + by_ * c)];
                            r.min = std::min(r.min, v);
                            r.max = std::max(r.max, v);
                        }
            }
}

std::size_t ValueRangeBlocks::block_of(std::size_t i, std::size_t j, std::size_t k) const {
    const std::size_t a = std::min(i / cells_per_block_, bx_ - 1);
    const std::size_t b = std::min(j / cells_per_block_, by_ - 1);
    const std::size_t c = std::min(k / cells_per_block_, bz_ - 1);
    return a + bx_ * (b + by_ * c);
}

}  // namespace hexray

#include "grid/block_cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "core/error.h"
#include "grid/hex_containment.h"

namespace hexray {
namespace {

std::size_t cells_along_axis(std::size_t nodes) { return nodes > 1 ? nodes - 1 : 0; }

std::string range_text(std::size_t a, std::size_t b) { return std::to_string(a) + ":" + std::to_string(b); }

CellRange checked_range(const CurvilinearGrid& grid, const std::optional<CellRange>& carve) {
    const GridDims d = grid.dims();
    const std::array<std::size_t, 3> n{cells_along_axis(d.nx), cells_along_axis(d.ny), cells_along_axis(d.nz)};
    if (!carve) return {0, n[0], 0, n[1], 0, n[2]};
    const CellRange& r = *carve;
    const std::array<std::array<std::size_t, 2>, 3> axes{{{r.i0, r.i1}, {r.j0, r.j1}, {r.k0, r.k1}}};
    for (std::size_t a = 0; a < 3; ++a)
        if (axes[a][0] >= axes[a][1] || axes[a][1] > n[a])
            throw InputError("carve " + range_text(r.i0, r.i1) + "," + range_text(r.j0, r.j1) + "," +
                             range_text(r.k0, r.k1) + ": the " + std::string(1, "ijk"[a]) + " range " +
                             range_text(axes[a][0], axes[a][1]) + " is empty or past the block's cells (expected " +
                             "a0 < a1 <= " + std::to_string(n[a]) + ")");
    return r;
}

bool inside_range(const CellRange& r, const CellIndex& c) {
    return c.i >= r.i0 && c.i < r.i1 && c.j >= r.j0 && c.j < r.j1 && c.k >= r.k0 && c.k < r.k1;
}

// The 12 edges' ends compared without a branch an edge (a cell is almost
// never collapsed, and the loop's branches were a good part of the table's
// build): the same answer, corner pairs (c, c | bit) for the clear bits of c.
bool has_zero_length_edge(const CellCorners& p) {
    constexpr std::array<std::array<std::uint8_t, 2>, 12> kEdges{
        {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
    bool zero = false;
    for (const auto& [a, b] : kEdges) zero |= (p[a].x == p[b].x) & (p[a].y == p[b].y) & (p[a].z == p[b].z);
    return zero;
}

}  // namespace

BlockCells::BlockCells(const CurvilinearGrid& grid, const std::vector<const NamedField*>& fields,
                       const std::optional<CellRange>& carve)
    : grid_(&grid), range_(checked_range(grid, carve)) {
    const GridDims d = grid.dims();
    // Cell ids and first nodes are 32-bit (and ~0u means "no cell"): a grid
    // past that is refused by name rather than wrapped around.
    if (grid.node_count() >= std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("a curvilinear block holds at most 4294967294 nodes; this grid has " +
                                std::to_string(grid.node_count()));
    cells_along_ = {cells_along_axis(d.nx), cells_along_axis(d.ny), cells_along_axis(d.nz)};
    cell_stride_ = {1, cells_along_[0], cells_along_[0] * cells_along_[1]};
    node_stride_ = {1, d.nx, d.nx * d.ny};
    for (std::size_t c = 0; c < 8; ++c)
        corner_offset_[c] = (c & 1) * node_stride_[0] + ((c >> 1) & 1) * node_stride_[1] + ((c >> 2) & 1) * node_stride_[2];
    const std::size_t cells = grid.cell_count();
    first_node_.resize(cells);
    flags_.assign(cells, 0);
    cell_size_.assign(cells, 0.0f);
    // The one place a field meets the grid's validity: a node whose value (of
    // any field sampled) is NaN or infinite is empty, like a blanked one, so
    // the cells touching it are holes, never sampled. Once a node, not once
    // for each of the up to eight cells it is a corner of.
    std::vector<std::uint8_t> node_usable(grid.node_count());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, node_usable.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& nodes) {
                          for (std::size_t n = nodes.begin(); n < nodes.end(); ++n)
                              node_usable[n] = grid.is_valid(n) && std::all_of(fields.begin(), fields.end(), [&](const NamedField* f) {
                                                   return std::isfinite(f->values[n]);
                                               });
                      });
    // The cells plane by plane in parallel, each plane's bounds and usable
    // count reduced after (minima, maxima and a count: the same in any order).
    struct Plane {
        glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
        std::size_t usable = 0;
    };
    const auto cell_plane = [&](std::size_t k, Plane& plane) {
        for (std::size_t j = 0; j < cells_along_[1]; ++j)
            for (std::size_t i = 0; i < cells_along_[0]; ++i) {
                const CellIndex ci{i, j, k};
                const auto c = static_cast<std::uint32_t>(i + cell_stride_[1] * j + cell_stride_[2] * k);
                first_node_[c] = static_cast<std::uint32_t>(grid.node_index(i, j, k));
                if (!inside_range(range_, ci)) continue;
                bool usable = true;
                for (std::size_t n = 0; n < 8 && usable; ++n) usable = node_usable[first_node_[c] + corner_offset_[n]] != 0;
                if (!usable) continue;
                const CellCorners p = corners(c);
                flags_[c] = static_cast<std::uint8_t>(kUsable | (has_zero_length_edge(p) ? kCollapsed : 0));
                // One pass over the corners for the size and the bounds: the
                // cell's minimum kept where it is below the plane's is the
                // corner the plane's own pass would have kept.
                const CellBounds bounds = cell_bounds(p);
                cell_size_[c] = static_cast<float>(glm::length(bounds.hi - bounds.lo));
                plane.lo = glm::min(plane.lo, bounds.lo);
                plane.hi = glm::max(plane.hi, bounds.hi);
                ++plane.usable;
            }
    };
    const Plane all = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, cells_along_[2]), Plane{},
        [&](const tbb::blocked_range<std::size_t>& planes, Plane sum) {
            for (std::size_t k = planes.begin(); k < planes.end(); ++k) cell_plane(k, sum);
            return sum;
        },
        [](Plane a, const Plane& b) {
            a.lo = glm::min(a.lo, b.lo);
            a.hi = glm::max(a.hi, b.hi);
            a.usable += b.usable;
            return a;
        });
    lo_ = all.lo;
    hi_ = all.hi;
    usable_count_ = all.usable;
}

CellIndex BlockCells::cell_index(std::uint32_t cell) const {
    const std::size_t cx = cells_along_[0], cy = cells_along_[1];
    return {cell % cx, (cell / cx) % cy, cell / (cx * cy)};
}

bool BlockCells::box_holds(std::uint32_t cell, const glm::dvec3& p, double reach) const {
    const std::size_t first = first_node_[cell];
    glm::dvec3 lo = grid_->point(first), hi = lo;
    for (std::size_t k = 1; k < 8; ++k) {
        const glm::dvec3& q = grid_->point(first + corner_offset_[k]);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    const double margin = (kCellBoxMargin + reach) * size(cell);
    return !(glm::any(glm::lessThan(p, lo - margin)) || glm::any(glm::greaterThan(p, hi + margin)));
}

std::optional<CellContainment> BlockCells::contains(std::uint32_t cell, const glm::dvec3& p, InversionHint& hint) const {
    if (!box_holds(cell, p)) return std::nullopt;
    const CellCorners c = corners(cell);
    if (const auto local = TrilinearMap(c, size(cell)).invert(p, hint)) {
        if (!within_cell(*local)) return std::nullopt;
        return CellContainment{glm::clamp(*local, 0.0, 1.0)};
    }
    // Newton failed: a singular Jacobian (collapsed there) or no convergence.
    if (hex_cell_contains(c, p)) return CellContainment{std::nullopt};
    return std::nullopt;
}

}  // namespace hexray

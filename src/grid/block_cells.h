#pragma once
// One block of a curvilinear grid as cells to sample: which cells take part
// (8 valid corners, finite values of every field sampled, inside the carve),
// where each one's corners are, and whether a point lies in one. Shared by
// the point locator and the sampler (grid/curvilinear_sampler.h), and through
// the sampler by the renderer, so "usable" has one definition.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "grid/curvilinear_grid.h"
#include "grid/hex_interpolation.h"

namespace hexray {

/// M §4.3's carving: cells i0 ≤ i < i1, j0 ≤ j < j1, k0 ≤ k < k1 of a block
/// take part; the rest are outside.
struct CellRange {
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
};

/// How far outside [0, 1]³ a point's local coordinates may fall and the
/// point still count as in the cell: well above Newton's tolerance
/// (1e-10 of the cell's size), well below anything visible.
inline constexpr double kContainmentTolerance = 1e-8;

/// Local coordinates in [0, 1]³ within kContainmentTolerance.
inline bool within_cell(const glm::dvec3& local) {
    const double t = kContainmentTolerance;
    return local.x >= -t && local.y >= -t && local.z >= -t && local.x <= 1.0 + t && local.y <= 1.0 + t &&
           local.z <= 1.0 + t;
}

/// The bounding box of a cell widened by this fraction of its size, for
/// filing and quick rejection: 100 times kContainmentTolerance, since a point
/// within the tolerance in local coordinates may lie a few cell sizes'
/// worth of it outside the box of a strongly warped cell.
inline constexpr double kCellBoxMargin = 100.0 * kContainmentTolerance;

/// A cell's bounding box, its corners' componentwise minimum and maximum
/// taken in corner order from corner 0, as cell_size (grid/hex_interpolation.h)
/// takes them: glm::length(hi - lo) is cell_size to the bit. Once a cell
/// where both its bounds and its size are wanted.
struct CellBounds {
    glm::dvec3 lo, hi;
};
inline CellBounds cell_bounds(const CellCorners& p) {
    CellBounds b{p[0], p[0]};
    for (const glm::dvec3& q : p) {
        b.lo = glm::min(b.lo, q);
        b.hi = glm::max(b.hi, q);
    }
    return b;
}

/// A point in a cell: its local coordinates where Newton's method found
/// them (clamped onto [0, 1]³); none where the cell is collapsed there and
/// only the exact surface test (grid/hex_containment.h) could tell.
struct CellContainment {
    std::optional<glm::dvec3> local;
};

class BlockCells {
public:
    /// `fields`: the fields whose values must be finite at a usable cell's
    /// corners. Throws InputError where `carve` is empty or reaches past the
    /// block's cells.
    BlockCells(const CurvilinearGrid& grid, const std::vector<const NamedField*>& fields,
               const std::optional<CellRange>& carve);

    const CurvilinearGrid& grid() const { return *grid_; }
    /// The carve, or every cell.
    const CellRange& range() const { return range_; }
    std::size_t cell_count() const { return first_node_.size(); }
    std::size_t usable_cell_count() const { return usable_count_; }
    bool usable(std::uint32_t cell) const { return (flags_[cell] & kUsable) != 0; }
    /// A usable cell with a zero-length edge (a wedge, a pole's cell).
    bool collapsed(std::uint32_t cell) const { return (flags_[cell] & kCollapsed) != 0; }

    /// Cells along i, j, k (nodes − 1); cell ids step by cell_stride(axis).
    std::size_t cells_along(std::size_t axis) const { return cells_along_[axis]; }
    std::size_t cell_stride(std::size_t axis) const { return cell_stride_[axis]; }
    std::size_t node_stride(std::size_t axis) const { return node_stride_[axis]; }
    CellIndex cell_index(std::uint32_t cell) const;
    std::uint32_t cell_id(const CellIndex& c) const {
        return static_cast<std::uint32_t>(c.i + cell_stride_[1] * c.j + cell_stride_[2] * c.k);
    }
    /// Corner 0's node (a table: the division cell_index needs costs more
    /// than gathering a cell); corner c's is that plus corner_offset(c).
    std::size_t first_node(std::uint32_t cell) const { return first_node_[cell]; }
    std::size_t corner_offset(std::size_t corner) const { return corner_offset_[corner]; }
    CellCorners corners(std::uint32_t cell) const {  // inline: the renderer gathers a cell a step
        CellCorners c;
        const std::size_t first = first_node_[cell];
        for (std::size_t k = 0; k < 8; ++k) c[k] = grid_->point(first + corner_offset_[k]);
        return c;
    }
    CornerValues values(std::uint32_t cell, const NamedField& field) const {
        CornerValues v;
        const std::size_t first = first_node_[cell];
        for (std::size_t k = 0; k < 8; ++k) v[k] = field.values[first + corner_offset_[k]];
        return v;
    }
    /// The cell's size (cell_size) as the renderer has always rounded it,
    /// to float: the scale of Newton's tolerance.
    double size(std::uint32_t cell) const { return cell_size_[cell]; }
    TrilinearMap map(std::uint32_t cell) const { return TrilinearMap(corners(cell), size(cell)); }

    /// Whether p lies in the (usable) cell: Newton's local coordinates in
    /// [0, 1]³ within kContainmentTolerance, or, where Newton fails (a
    /// singular Jacobian: the cell is collapsed there), the exact test
    /// against its 12 triangles. `hint` starts Newton and is moved to p on
    /// success.
    std::optional<CellContainment> contains(std::uint32_t cell, const glm::dvec3& p, InversionHint& hint) const;
    /// True where a cell's bounding box, widened by kCellBoxMargin of its
    /// size and then by `reach` times its size, holds p.
    bool box_holds(std::uint32_t cell, const glm::dvec3& p, double reach = 0.0) const;

    /// Bounds of the usable cells' nodes; lo > hi where there are none.
    glm::dvec3 bounds_min() const { return lo_; }
    glm::dvec3 bounds_max() const { return hi_; }

private:
    static constexpr std::uint8_t kUsable = 1, kCollapsed = 2;

    const CurvilinearGrid* grid_;
    CellRange range_;
    std::array<std::size_t, 3> cells_along_{}, cell_stride_{}, node_stride_{};
    std::array<std::size_t, 8> corner_offset_{};
    std::vector<std::uint32_t> first_node_;
    std::vector<std::uint8_t> flags_;
    std::vector<float> cell_size_;
    std::size_t usable_count_ = 0;
    glm::dvec3 lo_{0.0}, hi_{0.0};
};

}  // namespace hexray

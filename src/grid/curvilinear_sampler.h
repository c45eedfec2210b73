#pragma once
// The twin of grid/rectilinear_sampler.h for curvilinear blocks. It knows
// grids, never pixels or rays. Given a point it finds the containing cell
// (grid/point_locator.h: R §5's greedy walk over nodes from the previous
// answer, exact containment by the cell's trilinear map, a fallback locator
// that cannot fail) and returns the field's value there by nearest, inverse
// distance, R's physical trilinear or isoparametric interpolation (R §4).
// The renderer, which already knows the cell a ray is in, asks for the value
// in that cell (cell_value, cell_gradient); the resampler, which does not,
// asks for the value at a point (value, gradient). Both go through one
// interpolation dispatch, so they compute the same numbers.
//
// Where blocks overlap, the first block in order that holds a point answers.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "grid/block_cells.h"  // CellRange
#include "grid/curvilinear_grid.h"
#include "grid/hex_interpolation.h"
#include "grid/interpolation.h"
#include "grid/point_locator.h"

namespace hexray {

/// A cell of one block and the point's local coordinates in it, [0, 1]³.
struct PointLocation {
    std::uint32_t block = 0;
    std::uint32_t cell = 0;  // i + (nx − 1)·(j + (ny − 1)·k)
    glm::dvec3 local{0.0};
    /// False where the cell is collapsed at the point (Newton's method has
    /// no unique answer there): `local` is then the cell's centre, and
    /// isoparametric values fall back to inverse distance, counted.
    bool has_local = true;
};

/// Which path answered each locate(): the greedy walk, the fallback locator
/// (the walk stopped at a local minimum, R's Figure 1, had no start, or the
/// point lies on the boundary of the usable cells, where the fallback picks
/// its one cell), or neither (the point is outside every cell).
struct LocationCounts {
    std::uint64_t walk = 0;
    std::uint64_t fallback = 0;
    std::uint64_t outside = 0;
};

/// Per-thread state between consecutive locate() calls: the previous answer,
/// where the next walk starts, and Newton's state there (in `walk`, with the
/// cell's map, for PointLocator::step_within). Default-constructed: no
/// previous answer.
struct LocatorHint {
    bool has_previous = false;
    PointLocation previous;
    CellWalk walk;  // in previous.block, at previous.cell
};

/// A row of points along x, for CurvilinearSampler::sample_row: point i
/// (0 ≤ i < count) at (x0 + i·dx, y, z), visited in ascending i, or in
/// descending i where !forward (a serpentine path's return row).
struct SampleRow {
    double x0 = 0.0, dx = 0.0, y = 0.0, z = 0.0;
    std::size_t count = 0;
    bool forward = true;
};

struct CurvilinearBlock {
    const CurvilinearGrid* grid = nullptr;  // must outlive the sampler
    std::optional<CellRange> carve;         // none: every cell
};

/// How often the interpolation had to fall back, for reports.
struct InterpolationCounters {
    std::atomic<std::uint64_t> trilinear_fits{0};
    std::atomic<std::uint64_t> singular_fits{0};      // fell back to isoparametric
    std::atomic<std::uint64_t> failed_inversions{0};  // fell back to inverse distance
};

class CurvilinearSampler {
public:
    /// Throws InputError where a block lacks `field`, or a carve is empty or
    /// reaches past its block's cells.
    CurvilinearSampler(std::vector<CurvilinearBlock> blocks, std::string_view field, Interpolation method);
    /// With a second field (field index 1; the renderer's colour field). A
    /// usable cell has finite values of both. Empty: index 1 is `field`.
    CurvilinearSampler(std::vector<CurvilinearBlock> blocks, std::string_view field, std::string_view second_field,
                       Interpolation method);
    CurvilinearSampler(CurvilinearSampler&&) noexcept;
    CurvilinearSampler& operator=(CurvilinearSampler&&) noexcept;
    ~CurvilinearSampler();

    /// The cell holding p, or nullopt where no usable cell (8 valid corners,
    /// finite values, inside the carve) does. A point on the boundary of
    /// several cells of a block belongs to the lowest-numbered of them
    /// (grid/point_locator.h); where blocks overlap, the first block in order
    /// that holds the point answers. Thread-safe with one hint per thread.
    std::optional<PointLocation> locate(const glm::dvec3& p, LocatorHint& hint) const;

    /// The field (index 0 or 1) at p, or nullopt where p is in no usable cell.
    std::optional<double> value(const glm::dvec3& p, LocatorHint& hint, std::size_t field = 0) const;
    /// The value of field 0 and its gradient at p: the interpolant's own
    /// (isoparametric, physical trilinear), else central differences within
    /// the cell at a thousandth of its size.
    struct ValueAndGradient {
        double value;
        glm::dvec3 gradient;
    };
    std::optional<ValueAndGradient> value_and_gradient(const glm::dvec3& p, LocatorHint& hint) const;
    /// value() at every point of `row`, in its order, one hint carried
    /// along: where the value exists and is finite, values[i] is it (as a
    /// float) and valid[i] = 1; elsewhere both are left as they are. The
    /// same cells and values as value() point by point (to Newton's
    /// tolerance), without its per-point overheads: the walk's fast path is
    /// asked directly, the cell's corner values are gathered once for the
    /// points it holds, the counts are added once a row. `values` and
    /// `valid` hold at least row.count entries.
    void sample_row(const SampleRow& row, LocatorHint& hint, std::span<float> values, std::span<std::uint8_t> valid,
                    std::size_t field = 0) const;

    /// The value at p in a cell known to hold it (the renderer's: the ray is
    /// in that cell), from the cell's corners: the field by `field` index.
    /// `hint_cell` and `hint` (both or neither): Newton's state from the
    /// previous point, moved into `cell` by carry_hint first.
    double cell_value(std::uint32_t block, std::uint32_t cell, const glm::dvec3& p, std::size_t field,
                      std::uint32_t* hint_cell = nullptr, InversionHint* hint = nullptr) const;
    /// Field 0's gradient in a known cell by the interpolant's own formula;
    /// nullopt for nearest and inverse distance, or where Newton failed (the
    /// caller takes central differences).
    std::optional<glm::dvec3> cell_gradient(std::uint32_t block, std::uint32_t cell, const glm::dvec3& p) const;
    /// R's physical trilinear fit of a cell's field (index 0 or 1), made on
    /// first use; nullptr where it is singular or the method is not
    /// `trilinear` (for evaluating it along a ray, grid/segment_cubic.h).
    const PhysicalTrilinear* cell_fit(std::uint32_t block, std::uint32_t cell, std::size_t field) const {
        return method_ == Interpolation::trilinear ? trilinear_fit(block, cell, field) : nullptr;
    }

    /// Newton's hint, moved to `cell`: from a face neighbour the last point's
    /// local coordinates carry over shifted by one cell along the axis
    /// crossed; from elsewhere the hint starts afresh. `hint_cell` ~0u: none.
    void carry_hint(std::uint32_t block, std::uint32_t cell, std::uint32_t& hint_cell, InversionHint& hint) const;

    /// Bounds of the nodes of the usable cells of every block (after carving).
    glm::dvec3 bounds_min() const;
    glm::dvec3 bounds_max() const;

    /// Summed over every thread since construction.
    LocationCounts location_counts() const;

    /// Builds what point location needs on first use (every block's bins,
    /// PointLocator::build_bins) now: for a caller about to locate points
    /// from a parallel loop, so that the build's own parallel passes get
    /// every thread. Optional: without it the first point builds them.
    void prepare_location() const;
    const InterpolationCounters& interpolation_counters() const;

    Interpolation method() const { return method_; }
    std::size_t block_count() const;
    /// A block's cells: which are usable, their corners and sizes.
    const BlockCells& cells(std::uint32_t block) const;

    /// Bytes per cell of the sampler's tables, both lazy trilinear fits
    /// included (they exist only for `trilinear`), for memory estimates.
    static std::size_t table_bytes_per_cell();

private:
    struct Block;
    struct SampledCell;
    struct Shared;

    bool earlier_block_may_hold(std::uint32_t block, const glm::dvec3& p) const;
    /// locate() after its fast path declined (or was not tried).
    std::optional<PointLocation> locate_by_walk_or_bins(const glm::dvec3& p, LocatorHint& hint) const;
    SampledCell& sampled_cell(std::uint32_t block, std::uint32_t cell) const;
    const PhysicalTrilinear* trilinear_fit(std::uint32_t block, std::uint32_t cell, std::size_t field) const;
    double value_at(const PointLocation& at, const glm::dvec3& p, std::size_t field) const;

    std::vector<std::unique_ptr<Block>> blocks_;
    std::unique_ptr<Shared> shared_;  // counters: behind a pointer, so the sampler moves
    Interpolation method_;
    std::uint64_t serial_;  // this sampler among all made, for the per-thread cached cell
};

}  // namespace hexray

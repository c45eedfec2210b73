#pragma once
// Point location in one curvilinear block (R §5). Consecutive points of a
// resampling are neighbours, so location starts from the previous answer:
// where the point is near that cell, a few steps from cell to cell, each
// guided by Newton's local coordinates there (outside [0, 1]³ they point to
// the neighbour towards the point); further off, R's greedy walk along grid
// edges to ever nearer nodes until no neighbour is nearer, and the up to 8
// cells around that node tested for containment by their exact trilinear
// map (BlockCells::contains). R's Figure 1 shows the walk stopping at a node
// that is nearest only locally; then no incident cell holds the point, and
// the bins (grid/cell_bins.h), built once on first need, test every cell
// that can hold it. A point is outside only where none does.
//
// One point, one cell: where a point lies on the boundary of several usable
// cells (a shared face, edge or vertex, within kContainmentTolerance), it
// belongs to the one with the lowest cell id i + (nx − 1)·(j + (ny − 1)·k),
// whichever way it was reached, so the value there does not depend on the
// order points come in. On the boundary of the usable cells (the block's
// faces, a hole's, a carve's; a seam joins cells whose ids are not
// neighbours) and in collapsed cells, the bins decide that lowest cell. A
// cell that holds the point only by the exact test (collapsed there, so
// Newton found no local coordinates) comes after every cell where Newton
// did: a flattened cell does not take its face from the cell beside it.

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "grid/block_cells.h"
#include "grid/cell_bins.h"

namespace hexray {

/// Which way a point was found.
enum class LocatorPath { walk, fallback };

/// The walk's state between consecutive points of one block: the cell the
/// last point was found in, its trilinear map (built once, not once a
/// point), and Newton's state at that point. cell ~0u: none.
struct CellWalk {
    std::uint32_t cell = ~0u;
    CellIndex index;  // cell's (i, j, k): no divisions to find a neighbour
    std::array<TrilinearMap, 2> maps;  // cell's, and room for the next cell's
    std::size_t current = 0;           // which of maps is cell's
    InversionHint hint;
    /// The point before hint's, in the same cell, and its local
    /// coordinates: with equal steps along a row, 2·local − before's is the
    /// next point's guess (the secant, blind to a frozen J⁻¹'s age).
    bool has_before = false;
    glm::dvec3 before_local{0.0}, before_world{0.0};
    const TrilinearMap& map() const { return maps[current]; }
};

struct BlockLocation {
    std::uint32_t cell = 0;
    CellContainment at;
    InversionHint hint;  // Newton's state at the point, for the next one
    LocatorPath path = LocatorPath::walk;
};

class PointLocator {
public:
    /// `cells` must outlive the locator.
    explicit PointLocator(const BlockCells& cells) : cells_(&cells) {}

    /// The usable cell holding p by the rule above, or nullopt. `previous`: the
    /// cell of the previous answer in this block (where the walk starts) and
    /// Newton's hint there; none: the bins answer directly. Thread-safe.
    std::optional<BlockLocation> locate(const glm::dvec3& p, std::optional<std::uint32_t> previous,
                                        const InversionHint& hint) const;

    /// False where no usable cell can hold p, so that locate() answers
    /// nullopt without a walk: p outside the block's bounds, or no cell's
    /// widened box holds it (CellBins::some_box_holds). Never false where
    /// locate() or advance_within() would find a cell. Builds the bins.
    bool may_hold(const glm::dvec3& p) const;

    /// The fast path for a point next to the last one (the next node of an
    /// output row): from walk.cell, at most kCellSteps steps from cell to
    /// cell guided by Newton's local coordinates, as locate() steps (the
    /// inversions there by the chord method, grid/row_inversion.h). It
    /// answers only where that ends strictly inside a usable, uncollapsed
    /// cell (more than kContainmentTolerance from each face), where the
    /// rule above gives that cell whichever way it was reached; nullopt
    /// otherwise (near a face, at the usable cells' boundary, far off):
    /// then locate() decides. On an answer `walk` is moved to it.
    std::optional<BlockLocation> step_within(const glm::dvec3& p, CellWalk& walk) const;
    /// step_within without building its answer: true where it answers,
    /// then walk.cell is the cell and walk.hint.local p's local coordinates
    /// there (the inner loop of CurvilinearSampler::sample_row).
    bool advance_within(const glm::dvec3& p, CellWalk& walk) const;
    /// Points walk at `cell` with Newton's state `hint` (the map built once).
    void move_walk(CellWalk& walk, std::uint32_t cell, const InversionHint& hint) const;

    /// The node (as i, j, k) where R's greedy walk from `start` stops: no
    /// neighbour along a grid edge, within the carve's nodes, is nearer p.
    CellIndex walk_to_nearest_node(CellIndex start, const glm::dvec3& p) const;

    /// Builds the bins now (where the block has usable cells) rather than
    /// on the first point that needs them. Built inside a parallel loop
    /// they are built by one thread while the others wait on it, unable to
    /// help with the build's own parallel passes.
    void build_bins() const;

    /// Built yet (for tests, unsynchronised: the walk answered without them).
    bool bins_built() const { return bins_ != nullptr; }

private:
    /// At most this many steps from cell to cell before R's walk.
    static constexpr int kCellSteps = 4;
    /// The face neighbour towards local coordinates outside [0, 1]³ (one
    /// cell along each axis they leave), or nullopt at the usable cells'
    /// boundary.
    std::optional<std::uint32_t> neighbour_towards(CellIndex& cell, const glm::dvec3& local) const;
    std::optional<BlockLocation> step_cells(const glm::dvec3& p, std::uint32_t cell, InversionHint& hint) const;
    bool advance_into_neighbours(const glm::dvec3& p, CellWalk& walk, InversionHint& hint, glm::dvec3 local) const;
    std::optional<BlockLocation> from_walk(const glm::dvec3& p, std::uint32_t previous, const InversionHint& hint) const;
    std::optional<BlockLocation> from_bins(const glm::dvec3& p) const;
    /// The one cell a point found in `found` belongs to (see above).
    std::optional<BlockLocation> owner(const glm::dvec3& p, BlockLocation found) const;
    const CellBins& bins() const;

    const BlockCells* cells_;
    mutable std::once_flag bins_once_;
    mutable std::unique_ptr<CellBins> bins_;
};

}  // namespace hexray

#pragma once
// CONTRACT (to be implemented): the twin of grid/rectilinear_sampler.h for
// curvilinear blocks. It knows grids, never pixels or rays. Given a point it
// finds the containing cell (R §5: greedy walk over nodes from the previous
// answer, exact containment by the cell's trilinear map, a fallback locator
// that cannot fail) and returns the field's value there by nearest, inverse
// distance, R's physical trilinear or isoparametric interpolation (R §4).
// The renderer, which already knows the cell a ray is in, and the resampler,
// which does not, share this one implementation.
//
// The signatures below are what resample/ codes against; the implementation
// may add to them but keeps these.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "grid/curvilinear_grid.h"
#include "grid/interpolation.h"

namespace hexray {

/// M §4.3's carving: cells i0 ≤ i < i1, j0 ≤ j < j1, k0 ≤ k < k1 of a block
/// take part; the rest are outside.
struct CellRange {
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
};

/// A cell of one block and the point's local coordinates in it, [0, 1]³.
struct PointLocation {
    std::uint32_t block = 0;
    std::uint32_t cell = 0;  // i + (nx − 1)·(j + (ny − 1)·k)
    glm::dvec3 local{0.0};
};

/// Which path answered each locate(): the greedy walk, the fallback locator
/// (the walk stopped at a local minimum, R's Figure 1, or had no start), or
/// neither (the point is outside every cell).
struct LocationCounts {
    std::uint64_t walk = 0;
    std::uint64_t fallback = 0;
    std::uint64_t outside = 0;
};

/// Per-thread state between consecutive locate() calls: the previous answer,
/// where the next walk starts. Default-constructed: no previous answer.
struct LocatorHint {
    bool has_previous = false;
    PointLocation previous;
};

struct CurvilinearBlock {
    const CurvilinearGrid* grid = nullptr;  // must outlive the sampler
    std::optional<CellRange> carve;         // none: every cell
};

class CurvilinearSampler {
public:
    /// Throws InputError where a block lacks `field`.
    CurvilinearSampler(std::vector<CurvilinearBlock> blocks, std::string_view field, Interpolation method);

    /// The cell holding p, or nullopt where no usable cell (8 valid corners,
    /// inside the carve) does. A point on a face shared by two cells belongs
    /// to exactly one of them by a fixed rule; where blocks overlap, the first
    /// block in order that holds the point answers. Thread-safe with one hint
    /// per thread.
    std::optional<PointLocation> locate(const glm::dvec3& p, LocatorHint& hint) const;

    /// The field at p, or nullopt where p is in no usable cell.
    std::optional<double> value(const glm::dvec3& p, LocatorHint& hint) const;

    /// Bounds of the nodes of the usable cells of every block (after carving).
    glm::dvec3 bounds_min() const;
    glm::dvec3 bounds_max() const;

    /// Summed over every thread since construction.
    LocationCounts location_counts() const;
};

}  // namespace hexray

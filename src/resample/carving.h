#pragma once
// M §4.3's carving, as the command line gives it: per index axis an inclusive
// range of NODE indices, 0-based, i0:i1 meaning nodes i0, i0+1, ..., i1. The
// cells taking part are those whose 8 corners all lie in the ranges, cells
// i0 ≤ i < i1 — exactly grid/curvilinear_sampler.h's CellRange — and the
// carved grid has i1 − i0 + 1 nodes along i. (M's map program asks for the
// same six bounds, lower and upper per axis.)

#include <array>
#include <optional>

#include "grid/curvilinear_sampler.h"
#include "grid/rectilinear_grid.h"

namespace hexray {

/// Inclusive node ranges along i, j, k; nullopt: the whole axis.
struct NodeRanges {
    std::array<std::optional<std::array<std::size_t, 2>>, 3> axes;
};

/// The cells between the ranges' nodes. Throws InputError (naming --carve)
/// where a range runs past the grid's last node or holds fewer than 2 nodes.
CellRange carve_cells(const NodeRanges& ranges, GridDims dims);

/// Nodes along each axis of the carved part: i1 − i0 + 1, ...
GridDims carved_dims(const CellRange& cells);

/// Every cell of a grid of `dims`.
CellRange all_cells(GridDims dims);

}  // namespace hexray

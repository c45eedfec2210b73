#pragma once
// A structured grid's nodes as a splat's points (M §4.3: the nodes of the
// carved part of a curvilinear grid are the samples `map` distributes).

#include <string>
#include <vector>

#include "grid/block_cells.h"  // CellRange
#include "grid/curvilinear_grid.h"
#include "grid/rectilinear_grid.h"
#include "resample/splat_points.h"

namespace hexray {

/// Appends the valid nodes of `grid` in the node range of `cells` (nodes
/// i0..i1, j0..j1, k0..k1, i fastest) whose `field` value is finite. With
/// `spacing`, appends each one's structured_node_spacing beside it.
void append_structured_points(const CurvilinearGrid& grid, const std::string& field, const CellRange& cells,
                              SplatPoints& points, std::vector<double>* spacing);

/// A rectilinear grid's nodes, field and validity as a curvilinear grid's,
/// so it splats as any structured input does.
CurvilinearGrid rectilinear_as_curvilinear(const RectilinearGrid& grid);

}  // namespace hexray

#pragma once
// A field's gradient at every node of a rectilinear grid, in index units
// (per node step along each axis): central differences, half the difference
// of the two neighbours; one-sided at the grid's faces; zero along a
// single-plane axis. Computed once, so a ray marcher's lit sample
// interpolates three more channels instead of six extra field values (as
// VTK's ray casters precompute per-voxel normals). Divide by the spacing for
// a uniform grid's gradient in grid units.

#include <vector>

#include "grid/rectilinear_grid.h"

namespace hexray {

/// x, y and z components of each node in turn, nodes in the grid's order.
std::vector<float> node_gradients(const RectilinearGrid& grid, const NamedField& field);

}  // namespace hexray

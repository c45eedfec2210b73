#pragma once
// Whether a point lies in a hexahedral cell, for the cells where Newton's
// inversion of the trilinear map cannot say (grid/hex_interpolation.h): a
// collapsed cell (spherical_shells' poles, the blunt fin's wedges) has a
// singular Jacobian on its collapsed edge, so a point there has no unique
// local coordinates. The cell is taken as the closed solid bounded by its
// 12 triangles (grid/hex_cell.h), the same surface the renderer's rays cross,
// and the point is tested against it exactly (CGAL's predicates): on one of
// the triangles, or inside by the parity of a segment's crossings.

#include <glm/glm.hpp>

#include "grid/hex_interpolation.h"

namespace hexray {

/// True where p lies inside or on the closed surface of the cell's 12
/// triangles. Zero-area triangles are left out (they bound nothing), so a
/// fully collapsed cell contains only the points on its remaining triangles.
bool hex_cell_contains(const CellCorners& corners, const glm::dvec3& p);

}  // namespace hexray

#pragma once
// How far apart the input's points are around each point: what
// --adaptive-radius scales (M §6: "the relative grid spacing can be
// determined at every data sample").
//
// Structured input: M's own rule for the output grid (§4.5) applied to the
// input's cells at the node: the mean of the shortest and the longest edge
// between node (i, j, k) and its ±i, ±j, ±k neighbours inside the carved
// range, edges of zero length (a collapsed pole) left out.
// Scattered input: the distance to the k-th nearest other point
// (kCloudNeighbours), found with nanoflann's k-d tree. 0 where unknown.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "grid/curvilinear_grid.h"
#include "grid/block_cells.h"  // CellRange

namespace hexray {

/// The k of the k-th nearest neighbour: 8, about the nodes round a point of a
/// lattice (its 6 face neighbours and the first two beyond), so the radius
/// reaches past the nearest neighbours on every side of an evenly spread
/// cloud.
inline constexpr std::size_t kCloudNeighbours = 8;

/// Node (i, j, k) of `grid`, inside the node range of `cells` (nodes i0..i1,
/// ...): the mean of its shortest and longest edge to a valid neighbour in
/// the range.
double structured_node_spacing(const CurvilinearGrid& grid, const CellRange& cells, std::size_t i, std::size_t j,
                               std::size_t k);

/// Per point, the distance to its k-th nearest other point (0 for a cloud of
/// k points or fewer, or where k others share the point's position).
std::vector<double> cloud_point_spacing(std::span<const glm::dvec3> points, std::size_t k = kCloudNeighbours);

}  // namespace hexray

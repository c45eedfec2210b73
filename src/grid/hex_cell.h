#pragma once
// A hexahedral cell bounded by 12 triangles (R §3.3). Each quad face is split
// along the diagonal through its smallest global node index, a rule both
// cells sharing the face compute identically from the face's node indices, so
// a ray leaving one cell enters its neighbour through the same triangles.

#include <array>
#include <cstddef>
#include <cstdint>

#include "grid/curvilinear_grid.h"

namespace hexray {

/// The 6 faces as corner numbers (corner = di + 2·dj + 4·dk), each in cyclic
/// order: faces i−, i+, j−, j+, k−, k+.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaceCorners{{
    {0, 4, 6, 2},  // i−
    {1, 3, 7, 5},  // i+
    {0, 1, 5, 4},  // j−
    {2, 6, 7, 3},  // j+
    {0, 2, 3, 1},  // k−
    {4, 5, 7, 6},  // k+
}};

using NodeTriangle = std::array<std::size_t, 3>;

/// The 12 triangles as corner numbers, each triple ascending. Node indices
/// grow with (dk, dj, di) as corner numbers do, so the smallest corner number
/// of a face is its smallest node index in every cell: one table serves all
/// cells, and sorted corner numbers are sorted node indices.
using CornerTriangle = std::array<int, 3>;
const std::array<CornerTriangle, 12>& cell_corner_triangles();

/// For each of the 12 triangles, the same triangle as the neighbour across
/// its face numbers it (corner c there is corner c with the face's axis bit
/// flipped): where a ray walking from cell to cell enters the next one.
const std::array<int, 12>& triangles_across_faces();

/// The 18 edges of the 12 triangles (the cell's 12 edges and the 6 face
/// diagonals), each as (lower corner, higher corner), and for each triangle
/// (a, b, c) the indices of its edges ab, ac and bc. A test that evaluates
/// something once per edge, with a fixed orientation, shares it between the
/// two triangles of a face and the three faces at an edge.
using CornerEdge = std::array<int, 2>;
inline constexpr std::size_t kCellEdgeCount = 18;
const std::array<CornerEdge, kCellEdgeCount>& cell_corner_edges();
const std::array<std::array<std::uint8_t, 3>, 12>& triangle_edges();

/// The global node indices of a cell's 8 corners.
std::array<std::size_t, 8> cell_corner_nodes(const CurvilinearGrid& grid, const CellIndex& cell);

/// The two triangles of a quad face given its 4 node indices in cyclic order,
/// split along the diagonal through the smallest index.
std::array<NodeTriangle, 2> split_quad(const std::array<std::size_t, 4>& quad);

/// The 12 triangles bounding the cell, two per face in kHexFaceCorners order.
std::array<NodeTriangle, 12> cell_triangles(const CurvilinearGrid& grid, const CellIndex& cell);

}  // namespace hexray

#pragma once
// A hexahedral cell bounded by 12 triangles (R §3.3). Each quad face is split
// along the diagonal through its smallest global node index, a rule both
// cells sharing the face compute identically from the face's node indices, so
// a ray leaving one cell enters its neighbour through the same triangles.

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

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

namespace detail {
// split_quad's rule on corner numbers, each half sorted ascending; constexpr
// so the walk's per-cell loops see the tables as constants.
constexpr std::array<CornerTriangle, 12> make_corner_triangles() {
    std::array<CornerTriangle, 12> t{};
    const auto sorted = [](int a, int b, int c) {
        if (a > b) std::swap(a, b);
        if (b > c) std::swap(b, c);
        if (a > b) std::swap(a, b);
        return CornerTriangle{a, b, c};
    };
    for (std::size_t f = 0; f < 6; ++f) {
        const auto& q = kHexFaceCorners[f];
        std::size_t smallest = 0;
        for (std::size_t v = 1; v < 4; ++v)
            if (q[v] < q[smallest]) smallest = v;
        if (smallest % 2 == 0) {  // diagonal q0–q2
            t[2 * f] = sorted(q[0], q[1], q[2]);
            t[2 * f + 1] = sorted(q[0], q[2], q[3]);
        } else {  // diagonal q1–q3
            t[2 * f] = sorted(q[1], q[2], q[3]);
            t[2 * f + 1] = sorted(q[1], q[3], q[0]);
        }
    }
    return t;
}
}  // namespace detail

/// The table cell_corner_triangles() returns, as a constant.
inline constexpr std::array<CornerTriangle, 12> kCellCornerTriangles = detail::make_corner_triangles();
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

namespace detail {
struct EdgeTables {
    std::array<CornerEdge, kCellEdgeCount> edges{};
    std::array<std::array<std::uint8_t, 3>, 12> of_triangle{};
};
// Edges numbered in the order the triangles (ab, ac, bc) first name them.
constexpr EdgeTables make_edge_tables() {
    EdgeTables e;
    std::size_t count = 0;
    const auto index_of = [&](int lo, int hi) {
        for (std::size_t i = 0; i < count; ++i)
            if (e.edges[i][0] == lo && e.edges[i][1] == hi) return static_cast<std::uint8_t>(i);
        e.edges[count] = {lo, hi};
        return static_cast<std::uint8_t>(count++);
    };
    for (std::size_t t = 0; t < 12; ++t) {
        const auto [a, b, c] = kCellCornerTriangles[t];
        const std::uint8_t ab = index_of(a, b), ac = index_of(a, c), bc = index_of(b, c);
        e.of_triangle[t] = {ab, ac, bc};
    }
    return e;
}
inline constexpr EdgeTables kEdgeTables = make_edge_tables();
}  // namespace detail

/// The tables cell_corner_edges() and triangle_edges() return, as constants.
inline constexpr const std::array<CornerEdge, kCellEdgeCount>& kCellCornerEdges = detail::kEdgeTables.edges;
inline constexpr const std::array<std::array<std::uint8_t, 3>, 12>& kTriangleEdges = detail::kEdgeTables.of_triangle;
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

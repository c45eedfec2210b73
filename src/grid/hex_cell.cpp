#include "grid/hex_cell.h"

#include <algorithm>

namespace hexray {

std::array<std::size_t, 8> cell_corner_nodes(const CurvilinearGrid& grid, const CellIndex& cell) {
    std::array<std::size_t, 8> nodes{};
    for (int c = 0; c < 8; ++c)
        nodes[static_cast<std::size_t>(c)] =
            grid.node_index(cell.i + static_cast<std::size_t>(c & 1), cell.j + static_cast<std::size_t>((c >> 1) & 1),
                            cell.k + static_cast<std::size_t>((c >> 2) & 1));
    return nodes;
}

std::array<NodeTriangle, 2> split_quad(const std::array<std::size_t, 4>& q) {
    const auto smallest = static_cast<std::size_t>(std::min_element(q.begin(), q.end()) - q.begin());
    if (smallest % 2 == 0) return {{{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}};  // diagonal q0–q2
    return {{{q[1], q[2], q[3]}, {q[1], q[3], q[0]}}};                         // diagonal q1–q3
}

const std::array<CornerTriangle, 12>& cell_corner_triangles() { return kCellCornerTriangles; }

const std::array<int, 12>& triangles_across_faces() {
    static const std::array<int, 12> table = [] {
        const auto& triangles = cell_corner_triangles();
        std::array<int, 12> across{};
        for (std::size_t t = 0; t < 12; ++t) {
            const std::size_t face = t / 2, axis_bit = std::size_t{1} << (face / 2);
            CornerTriangle seen{};
            for (std::size_t v = 0; v < 3; ++v) seen[v] = triangles[t][v] ^ static_cast<int>(axis_bit);
            std::sort(seen.begin(), seen.end());
            const std::size_t other_face = face ^ 1;
            across[t] = static_cast<int>(triangles[2 * other_face] == seen ? 2 * other_face : 2 * other_face + 1);
        }
        return across;
    }();
    return table;
}

const std::array<CornerEdge, kCellEdgeCount>& cell_corner_edges() { return kCellCornerEdges; }
const std::array<std::array<std::uint8_t, 3>, 12>& triangle_edges() { return kTriangleEdges; }

std::array<NodeTriangle, 12> cell_triangles(const CurvilinearGrid& grid, const CellIndex& cell) {
    const auto nodes = cell_corner_nodes(grid, cell);
    std::array<NodeTriangle, 12> triangles{};
    const auto& local = cell_corner_triangles();
    for (std::size_t t = 0; t < 12; ++t)
        for (std::size_t v = 0; v < 3; ++v) triangles[t][v] = nodes[static_cast<std::size_t>(local[t][v])];
    return triangles;
}

}  // namespace hexray

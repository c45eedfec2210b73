#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "grid/hex_cell.h"

namespace hexray {
namespace {

CurvilinearGrid unit_lattice(std::size_t n) {
    std::vector<glm::dvec3> points;
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < n; ++i) points.emplace_back(double(i), double(j), double(k));
    return CurvilinearGrid(GridDims{n, n, n}, std::move(points));
}

NodeTriangle sorted(NodeTriangle t) {
    std::sort(t.begin(), t.end());
    return t;
}

TEST(HexCell, SplitQuadCutsAlongTheDiagonalThroughTheSmallestIndex) {
    const auto halves = split_quad({7, 3, 9, 12});
    // The smallest index, 3, is the second corner: the diagonal is 3–12.
    for (const auto& t : halves) {
        EXPECT_NE(std::find(t.begin(), t.end(), 3u), t.end());
        EXPECT_NE(std::find(t.begin(), t.end(), 12u), t.end());
    }
    EXPECT_EQ(sorted(halves[0]) == sorted({3, 7, 12}) || sorted(halves[1]) == sorted({3, 7, 12}), true);
    EXPECT_EQ(sorted(halves[0]) == sorted({3, 9, 12}) || sorted(halves[1]) == sorted({3, 9, 12}), true);
}

TEST(HexCell, TwelveTrianglesCoverTheSixFacesOnce) {
    const CurvilinearGrid grid = unit_lattice(3);
    const auto triangles = cell_triangles(grid, {1, 0, 1});
    std::set<NodeTriangle> distinct;
    for (const auto& t : triangles) distinct.insert(sorted(t));
    EXPECT_EQ(distinct.size(), 12u);
    const auto corners = cell_corner_nodes(grid, {1, 0, 1});
    for (const auto& t : triangles)
        for (auto node : t) EXPECT_NE(std::find(corners.begin(), corners.end(), node), corners.end());
}

TEST(HexCell, NeighboursAcrossAFaceNameItsTrianglesAlike) {
    // Triangle t of a cell and triangle across[t] of the neighbour across
    // t's face are the same three nodes: the walk's hand-over is exact.
    const CurvilinearGrid grid = unit_lattice(3);
    const auto& across = triangles_across_faces();
    const CellIndex cell{0, 0, 0};
    const std::array<CellIndex, 3> plus_neighbours{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const auto mine = cell_triangles(grid, cell);
    for (int axis = 0; axis < 3; ++axis) {
        const auto theirs = cell_triangles(grid, plus_neighbours[axis]);
        for (int t = 4 * axis + 2; t < 4 * axis + 4; ++t) {  // the + face of this axis
            EXPECT_EQ(across[t] / 2, 2 * axis) << "triangle " << t;  // lands on the neighbour's − face
            EXPECT_EQ(sorted(mine[t]), sorted(theirs[across[t]])) << "triangle " << t;
            EXPECT_EQ(across[across[t]], t);
        }
    }
}

TEST(HexCell, EighteenEdgesServeTheTwelveTriangles) {
    const auto& edges = cell_corner_edges();
    const auto& triangles = cell_corner_triangles();
    const auto& of_triangle = triangle_edges();
    std::set<CornerEdge> distinct(edges.begin(), edges.end());
    EXPECT_EQ(distinct.size(), kCellEdgeCount);
    int cell_edges = 0;
    for (const auto& [lo, hi] : edges) {
        EXPECT_LT(lo, hi);
        const int differing_bits = __builtin_popcount(static_cast<unsigned>(lo ^ hi));
        EXPECT_TRUE(differing_bits == 1 || differing_bits == 2) << lo << "-" << hi;  // an edge or a face diagonal
        cell_edges += differing_bits == 1;
    }
    EXPECT_EQ(cell_edges, 12);
    for (std::size_t t = 0; t < 12; ++t) {
        const auto [a, b, c] = triangles[t];
        EXPECT_EQ(edges[of_triangle[t][0]], (CornerEdge{a, b}));
        EXPECT_EQ(edges[of_triangle[t][1]], (CornerEdge{a, c}));
        EXPECT_EQ(edges[of_triangle[t][2]], (CornerEdge{b, c}));
    }
}

TEST(HexCell, TheConstantTrianglesAreSplitQuadsRuleOnCornerNumbers) {
    // kCellCornerTriangles is computed at compile time by its own copy of
    // the split; it must be split_quad's, sorted, face by face.
    for (std::size_t f = 0; f < 6; ++f) {
        std::array<std::size_t, 4> quad{};
        for (std::size_t v = 0; v < 4; ++v) quad[v] = static_cast<std::size_t>(kHexFaceCorners[f][v]);
        const auto halves = split_quad(quad);
        for (std::size_t h = 0; h < 2; ++h) {
            CornerTriangle expected{static_cast<int>(halves[h][0]), static_cast<int>(halves[h][1]),
                                    static_cast<int>(halves[h][2])};
            std::sort(expected.begin(), expected.end());
            EXPECT_EQ(kCellCornerTriangles[2 * f + h], expected) << "face " << f << " half " << h;
        }
    }
    EXPECT_EQ(&cell_corner_triangles(), &kCellCornerTriangles);
    EXPECT_EQ(&cell_corner_edges(), &kCellCornerEdges);
    EXPECT_EQ(&triangle_edges(), &kTriangleEdges);
}

}  // namespace
}  // namespace hexray

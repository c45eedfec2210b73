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

}  // namespace
}  // namespace hexray

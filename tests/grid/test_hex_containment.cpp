// hex_cell_contains: the exact test for cells Newton cannot invert.

#include <gtest/gtest.h>

#include "grid/hex_containment.h"

namespace hexray {
namespace {

CellCorners unit_cube() {
    CellCorners c{};
    for (std::size_t k = 0; k < 8; ++k) c[k] = glm::dvec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    return c;
}

// The cube with its edge at x = 1, z = 1 squeezed onto x = 0: corners 5 and
// 7 move onto 4 and 6, a wedge with a collapsed top face.
CellCorners wedge() {
    CellCorners c = unit_cube();
    c[5] = c[4];
    c[7] = c[6];
    return c;
}

TEST(HexContainment, UnitCubeInsideOutsideAndOnItsSurface) {
    const CellCorners c = unit_cube();
    EXPECT_TRUE(hex_cell_contains(c, {0.5, 0.5, 0.5}));
    EXPECT_TRUE(hex_cell_contains(c, {0.3, 0.9, 0.1}));
    EXPECT_TRUE(hex_cell_contains(c, {1.0, 0.5, 0.5})) << "a face";
    EXPECT_TRUE(hex_cell_contains(c, {1.0, 1.0, 0.5})) << "an edge";
    EXPECT_TRUE(hex_cell_contains(c, {1.0, 1.0, 1.0})) << "a vertex";
    EXPECT_TRUE(hex_cell_contains(c, {0.5, 0.5, 0.0})) << "on the face diagonal";
    EXPECT_FALSE(hex_cell_contains(c, {1.0 + 1e-15, 0.5, 0.5}));
    EXPECT_FALSE(hex_cell_contains(c, {-0.1, 0.5, 0.5}));
    EXPECT_FALSE(hex_cell_contains(c, {2.0, 2.0, 2.0}));
}

TEST(HexContainment, WedgeHoldsItsCollapsedEdgeAndItsInteriorOnly) {
    const CellCorners c = wedge();  // x ≤ 1 − z
    EXPECT_TRUE(hex_cell_contains(c, {0.0, 0.5, 1.0})) << "on the collapsed edge";
    EXPECT_TRUE(hex_cell_contains(c, {0.2, 0.5, 0.5}));
    EXPECT_TRUE(hex_cell_contains(c, {0.5, 0.3, 0.5})) << "on the slanted face";
    EXPECT_FALSE(hex_cell_contains(c, {0.6, 0.3, 0.5}));
    EXPECT_FALSE(hex_cell_contains(c, {0.9, 0.5, 0.9})) << "in the cube's box, cut away from the wedge";
}

TEST(HexContainment, CellCollapsedToASegmentHoldsNothing) {
    // Every triangle has zero area: no surface bounds anything, so the
    // locator gives its points to a neighbour that has volume.
    CellCorners c{};
    for (std::size_t k = 0; k < 8; ++k) c[k] = glm::dvec3(0.0, 0.0, static_cast<double>(k & 1));
    EXPECT_FALSE(hex_cell_contains(c, {0.0, 0.0, 0.5}));
    EXPECT_FALSE(hex_cell_contains(c, {0.1, 0.0, 0.5}));
}

TEST(HexContainment, CellCollapsedToAQuadHoldsItsQuad) {
    // The top face pressed onto the bottom: a flat cell whose two faces
    // coincide; a point on them is on its triangles.
    CellCorners c = unit_cube();
    for (std::size_t k = 4; k < 8; ++k) c[k].z = 0.0;
    EXPECT_TRUE(hex_cell_contains(c, {0.5, 0.25, 0.0}));
    EXPECT_FALSE(hex_cell_contains(c, {0.5, 0.25, 1e-12}));
}

}  // namespace
}  // namespace hexray

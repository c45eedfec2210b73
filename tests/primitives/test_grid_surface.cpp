// GridSurface (src/primitives/grid_surface.h): faces of a structured grid
// picked by index, split along the volume's diagonals, blanked quads left out,
// coloured per node.

#include <algorithm>
#include <set>

#include "grid/hex_cell.h"
#include "gtest/gtest.h"
#include "primitives/grid_surface.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

std::shared_ptr<CurvilinearGrid> lattice(GridDims dims) {
    return test::grid_from(
        dims, [](std::size_t i, std::size_t j, std::size_t k) { return glm::dvec3(double(i), double(j), double(k)); },
        [](const glm::dvec3& p) { return p.x; });
}

GridFaceRange plane(const GridDims& d, int axis, std::size_t index) {
    GridFaceRange f;
    f.axis = axis;
    f.hi = {d.nx - 1, d.ny - 1, d.nz - 1};
    f.lo[axis] = f.hi[axis] = index;
    return f;
}

TEST(GridSurface, FaceSelectionCountsAreExact) {
    const GridDims d{5, 4, 3};
    const auto grid = lattice(d);
    const GridFaceRange k0 = plane(d, 2, 0);
    const GridSurfaceGeometry bottom = grid_surface_geometry(*grid, std::span(&k0, 1));
    EXPECT_EQ(bottom.quads, 4u * 3u);
    EXPECT_EQ(bottom.mesh.triangles.size(), 2u * 4 * 3);
    EXPECT_EQ(bottom.mesh.positions.size(), 5u * 4u);  // shared nodes are one vertex
    for (const glm::dvec3& p : bottom.mesh.positions) EXPECT_EQ(p.z, 0.0);

    GridFaceRange part = plane(d, 0, 4);  // i = max, j in 1:3, k in 0:1
    part.lo[1] = 1;
    part.hi[1] = 3;
    part.hi[2] = 1;
    const GridSurfaceGeometry side = grid_surface_geometry(*grid, std::span(&part, 1));
    EXPECT_EQ(side.quads, 2u * 1u);
    EXPECT_EQ(side.mesh.triangles.size(), 4u);
    for (const glm::dvec3& p : side.mesh.positions) EXPECT_EQ(p.x, 4.0);

    const std::vector<GridFaceRange> both{k0, part};
    EXPECT_EQ(grid_surface_geometry(*grid, both).mesh.triangles.size(), 24u + 4u);
}

TEST(GridSurface, TrianglesAreTheVolumesCellFaceTriangles) {
    const GridDims d{4, 4, 3};
    const auto grid = lattice(d);
    const GridFaceRange k0 = plane(d, 2, 0);
    const GridSurfaceGeometry surface = grid_surface_geometry(*grid, std::span(&k0, 1));
    // Every cell of the bottom layer's k− face: its two triangles, as the volume splits them.
    std::set<std::array<std::size_t, 3>> volume_triangles;
    for (std::size_t j = 0; j + 1 < d.ny; ++j)
        for (std::size_t i = 0; i + 1 < d.nx; ++i) {
            const auto triangles = cell_triangles(*grid, CellIndex{i, j, 0});
            for (int t = 8; t < 10; ++t) {  // k− face
                auto sorted = triangles[t];
                std::sort(sorted.begin(), sorted.end());
                volume_triangles.insert(sorted);
            }
        }
    ASSERT_EQ(volume_triangles.size(), surface.mesh.triangles.size());
    for (const auto& t : surface.mesh.triangles) {
        std::array<std::size_t, 3> nodes{surface.nodes[t[0]], surface.nodes[t[1]], surface.nodes[t[2]]};
        std::sort(nodes.begin(), nodes.end());
        EXPECT_TRUE(volume_triangles.count(nodes)) << nodes[0] << " " << nodes[1] << " " << nodes[2];
    }
}

TEST(GridSurface, BlankedQuadsAreLeftOut) {
    const GridDims d{5, 5, 2};
    auto grid = lattice(d);
    std::vector<std::int32_t> iblank(grid->node_count(), 1);
    iblank[grid->node_index(2, 2, 0)] = 0;  // an interior node: its 4 quads go
    grid->set_iblank(iblank);
    const GridFaceRange k0 = plane(d, 2, 0);
    const GridSurfaceGeometry surface = grid_surface_geometry(*grid, std::span(&k0, 1));
    EXPECT_EQ(surface.quads, 16u);
    EXPECT_EQ(surface.omitted_quads, 4u);
    EXPECT_EQ(surface.mesh.triangles.size(), 2u * 12);
    EXPECT_EQ(std::count(surface.nodes.begin(), surface.nodes.end(), grid->node_index(2, 2, 0)), 0);
    // A non-finite colour value leaves its quads out too.
    std::vector<float> field(grid->node_count(), 1.0f);
    field[grid->node_index(0, 0, 0)] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(grid_surface_geometry(*grid, std::span(&k0, 1), &field).omitted_quads, 5u);
}

TEST(GridSurface, RangesOutsideTheGridAreRefused) {
    const GridDims d{3, 3, 3};
    const auto grid = lattice(d);
    GridFaceRange f = plane(d, 2, 3);  // k = 3 of 0..2
    EXPECT_THROW(grid_surface_geometry(*grid, std::span(&f, 1)), std::invalid_argument);
    f = plane(d, 1, 0);
    f.hi[2] = 1;
    f.lo[2] = 2;
    EXPECT_THROW(grid_surface_geometry(*grid, std::span(&f, 1)), std::invalid_argument);
}

TEST(GridSurface, IsARenderableWithNodeColours) {
    const GridDims d{3, 3, 2};
    const auto grid = lattice(d);
    const GridFaceRange k0 = plane(d, 2, 0);
    const GridSurfaceGeometry geometry = grid_surface_geometry(*grid, std::span(&k0, 1));
    std::vector<glm::dvec3> colors(geometry.nodes.size(), glm::dvec3(1.0, 0.0, 0.0));
    GridSurface surface(geometry, Transform(), colors);
    EXPECT_EQ(surface.kind(), "grid_surface");
    EXPECT_EQ(surface.triangle_count(), 8u);
    EXPECT_THROW(GridSurface(geometry, Transform(), {glm::dvec3(1.0)}), std::invalid_argument);
}

// Gouraud shading: the node colours interpolated across each triangle. A
// colour linear in x is reproduced exactly at any point of the face, under
// an ambient light of intensity 1 (colour × 1).
TEST(GridSurface, NodeColoursAreInterpolatedAcrossTheFace) {
    const GridDims d{3, 3, 2};
    const auto grid = lattice(d);
    const GridFaceRange k0 = plane(d, 2, 0);
    const GridSurfaceGeometry geometry = grid_surface_geometry(*grid, std::span(&k0, 1));
    std::vector<glm::dvec3> colors;
    for (std::size_t node : geometry.nodes) {
        const double x = grid->point(node).x / 2.0;
        colors.push_back({x, 0.25, 1.0 - x});
    }
    const GridSurface surface(geometry, Transform(), colors);
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 1.0;
    const std::vector<Light> lights{ambient};
    std::vector<ElementId> ids(surface.triangle_count());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<ElementId>(i);
    for (const glm::dvec2 at : {glm::dvec2(0.7, 0.4), glm::dvec2(1.3, 1.9), glm::dvec2(0.2, 1.1)}) {
        Ray ray;
        ray.origin = {at.x, at.y, -5.0};
        ray.direction = {0.0, 0.0, 1.0};
        IntersectionList list;
        surface.intersect(ray, ids, 0, list);
        ASSERT_EQ(list.size(), 1u) << at.x << ", " << at.y;
        Pixel pixel;
        surface.shade(ray, list.entries()[0], {10.0, 10.0}, ShadeContext{lights, {}}, pixel);
        EXPECT_NEAR(pixel.color().x, at.x / 2.0, 1e-12);
        EXPECT_NEAR(pixel.color().y, 0.25, 1e-12);
        EXPECT_NEAR(pixel.color().z, 1.0 - at.x / 2.0, 1e-12);
    }
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "grid/rectilinear_sampler.h"

namespace hexray {
namespace {

// Local coordinates come from one subtraction and one division of plane
// positions of order 1–10: a few ulps.
constexpr double kLocal = 1e-14;
// Interpolated values: a weighted sum of 8 node values of order 1–30, the
// weights products of local coordinates: rounding of a few ulps of 30.
constexpr double kValue = 1e-13;

constexpr Interpolation kMethods[] = {Interpolation::nearest, Interpolation::trilinear,
                                      Interpolation::inverse_distance, Interpolation::isoparametric};

// v = 1 + 2x − 3y + 4z: on planes that are multiples of 1/4 every node value
// is a multiple of 1/4 well inside float's 24 bits, so storing it as float
// loses nothing and trilinear must reproduce it to rounding.
double linear(const glm::dvec3& p) { return 1.0 + 2.0 * p.x - 3.0 * p.y + 4.0 * p.z; }

NamedField& fill(RectilinearGrid& grid, const std::string& name, double (*f)(const glm::dvec3&)) {
    const GridDims d = grid.dims();
    std::vector<float> values(grid.node_count());
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const double v = f(grid.node_position(i, j, k));
                values[grid.node_index(i, j, k)] = static_cast<float>(v);
                EXPECT_EQ(static_cast<double>(static_cast<float>(v)), v) << "not exact in float";
            }
    return grid.add_field(name, std::move(values));
}

RectilinearGrid variable_grid() {
    return RectilinearGrid({0.0, 0.5, 2.0, 2.25, 4.0}, {-1.0, 0.0, 0.25, 3.0}, {1.0, 1.75, 2.0});
}

TEST(RectilinearSampler, LocateOnUniformPlanes) {
    const auto grid = RectilinearGrid::uniform({5, 3, 2}, {1.0, -2.0, 0.0}, {0.5, 2.0, 4.0});
    const RectilinearSampler s(grid);
    const CellLocation c = s.locate({1.3, 1.0, 3.0});
    EXPECT_EQ(c.i, 0u);
    EXPECT_EQ(c.j, 1u);
    EXPECT_EQ(c.k, 0u);
    EXPECT_NEAR(c.local.x, 0.6, kLocal);
    EXPECT_NEAR(c.local.y, 0.5, kLocal);
    EXPECT_NEAR(c.local.z, 0.75, kLocal);

    const CellLocation d = s.locate({2.9, -1.5, 0.5});
    EXPECT_EQ(d.i, 3u);
    EXPECT_EQ(d.j, 0u);
    EXPECT_EQ(d.k, 0u);
    EXPECT_NEAR(d.local.x, 0.8, kLocal);
    EXPECT_NEAR(d.local.y, 0.25, kLocal);
    EXPECT_NEAR(d.local.z, 0.125, kLocal);

    // The far corner of the grid lies in the last cell, at local 1.
    const CellLocation top = s.locate(grid.bounds_max());
    EXPECT_EQ(top.i, 3u);
    EXPECT_EQ(top.j, 1u);
    EXPECT_EQ(top.k, 0u);
    EXPECT_EQ(top.local, glm::dvec3(1.0));
    const CellLocation bottom = s.locate(grid.bounds_min());
    EXPECT_EQ(bottom.i, 0u);
    EXPECT_EQ(bottom.j, 0u);
    EXPECT_EQ(bottom.k, 0u);
    EXPECT_EQ(bottom.local, glm::dvec3(0.0));
}

TEST(RectilinearSampler, LocateOnVariablePlanes) {
    const auto grid = variable_grid();
    const RectilinearSampler s(grid);
    const CellLocation c = s.locate({1.25, 0.125, 1.9});
    EXPECT_EQ(c.i, 1u);
    EXPECT_EQ(c.j, 1u);
    EXPECT_EQ(c.k, 1u);
    EXPECT_NEAR(c.local.x, 0.5, kLocal);
    EXPECT_NEAR(c.local.y, 0.5, kLocal);
    EXPECT_NEAR(c.local.z, 0.6, kLocal);

    const CellLocation d = s.locate({3.5, 2.0, 1.25});
    EXPECT_EQ(d.i, 3u);
    EXPECT_EQ(d.j, 2u);
    EXPECT_EQ(d.k, 0u);
    EXPECT_NEAR(d.local.x, (3.5 - 2.25) / 1.75, kLocal);
    EXPECT_NEAR(d.local.y, (2.0 - 0.25) / 2.75, kLocal);
    EXPECT_NEAR(d.local.z, (1.25 - 1.0) / 0.75, kLocal);

    // On an interior plane either neighbouring cell will do, as long as the
    // cell and local coordinate name that plane.
    const CellLocation e = s.locate({2.25, 0.0, 1.75});
    EXPECT_TRUE((e.i == 3 && e.local.x == 0.0) || (e.i == 2 && e.local.x == 1.0)) << e.i << " " << e.local.x;
    EXPECT_TRUE((e.j == 1 && e.local.y == 0.0) || (e.j == 0 && e.local.y == 1.0)) << e.j << " " << e.local.y;
    EXPECT_TRUE((e.k == 1 && e.local.z == 0.0) || (e.k == 0 && e.local.z == 1.0)) << e.k << " " << e.local.z;
}

TEST(RectilinearSampler, LocateClampsOutsideTheGrid) {
    for (const RectilinearGrid& grid :
         {variable_grid(), RectilinearGrid::uniform({5, 4, 3}, {0.0, -1.0, 1.0}, {1.0, 0.25, 0.5})}) {
        const RectilinearSampler s(grid);
        const CellLocation below = s.locate({-100.0, -1e9, 0.0});
        EXPECT_EQ(below.i, 0u);
        EXPECT_EQ(below.j, 0u);
        EXPECT_EQ(below.k, 0u);
        EXPECT_EQ(below.local, glm::dvec3(0.0));
        const CellLocation above = s.locate({100.0, 1e9, 50.0});
        EXPECT_EQ(above.i, 3u);
        EXPECT_EQ(above.j, 2u);
        EXPECT_EQ(above.k, 1u);
        EXPECT_EQ(above.local, glm::dvec3(1.0));
        // One axis out, the others in.
        const CellLocation mixed = s.locate({1.25, 1e9, -7.0});
        EXPECT_EQ(mixed.j, 2u);
        EXPECT_EQ(mixed.local.y, 1.0);
        EXPECT_EQ(mixed.k, 0u);
        EXPECT_EQ(mixed.local.z, 0.0);
        // Clamped values are the boundary's values.
        RectilinearGrid g = grid;
        const NamedField& f = fill(g, "v", linear);
        const RectilinearSampler sg(g);
        const auto v = sg.value(f, {100.0, 1e9, 50.0}, Interpolation::trilinear);
        ASSERT_TRUE(v.has_value());
        EXPECT_EQ(*v, linear(g.bounds_max()));
        // Every method sees an outside point as the clamped point on the boundary.
        const glm::dvec3 outside(1.3, -50.0, 1.6), clamped(1.3, g.bounds_min().y, 1.6);
        for (Interpolation m : kMethods) {
            const auto out = sg.value(f, outside, m), in = sg.value(f, clamped, m);
            ASSERT_TRUE(out.has_value() && in.has_value()) << to_string(m);
            EXPECT_NEAR(*out, *in, kValue) << to_string(m);
        }
    }
}

TEST(RectilinearSampler, AllMethodsAgreeExactlyAtNodes) {
    // Non-dyadic spacings too: a node's position goes through the same
    // arithmetic as the plane it lies on.
    for (RectilinearGrid grid :
         {variable_grid(), RectilinearGrid::uniform({4, 3, 5}, {0.1, -0.3, 2.0}, {0.1, 0.7, 0.3})}) {
        std::vector<float> values(grid.node_count());
        for (std::size_t n = 0; n < values.size(); ++n) values[n] = static_cast<float>((n * 37) % 23) - 11.0f;
        const NamedField& f = grid.add_field("v", values);
        const RectilinearSampler s(grid);
        const GridDims d = grid.dims();
        for (std::size_t k = 0; k < d.nz; ++k)
            for (std::size_t j = 0; j < d.ny; ++j)
                for (std::size_t i = 0; i < d.nx; ++i) {
                    const glm::dvec3 p = grid.node_position(i, j, k);
                    const double want = f.values[grid.node_index(i, j, k)];
                    for (Interpolation m : kMethods) {
                        const auto v = s.value(f, p, m);
                        ASSERT_TRUE(v.has_value());
                        EXPECT_EQ(*v, want) << to_string(m) << " at node " << i << "," << j << "," << k;
                    }
                }
    }
}

TEST(RectilinearSampler, TrilinearReproducesALinearFieldExactly) {
    for (RectilinearGrid grid :
         {variable_grid(), RectilinearGrid::uniform({6, 5, 4}, {-1.0, 0.5, 2.0}, {0.25, 0.5, 1.0})}) {
        const NamedField& f = fill(grid, "v", linear);
        const RectilinearSampler s(grid);
        std::mt19937 rng(5);
        const glm::dvec3 lo = grid.bounds_min(), hi = grid.bounds_max();
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int n = 0; n < 500; ++n) {
            const glm::dvec3 p = lo + glm::dvec3(u(rng), u(rng), u(rng)) * (hi - lo);
            for (Interpolation m : {Interpolation::trilinear, Interpolation::isoparametric}) {
                const auto v = s.value(f, p, m);
                ASSERT_TRUE(v.has_value());
                // Exact but for rounding in the weights: within 1e-12 relative
                // to the field's scale (|v| ≤ 30 on these grids).
                EXPECT_NEAR(*v, linear(p), kValue) << p.x << " " << p.y << " " << p.z;
            }
        }
    }
}

TEST(RectilinearSampler, NearestAndInverseDistanceInsideACell) {
    auto grid = RectilinearGrid::uniform({2, 2, 2}, glm::dvec3(0.0), glm::dvec3(1.0));
    const NamedField& f = grid.add_field("v", {0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f});
    const RectilinearSampler s(grid);
    // Nearest: the corner whose octant holds the point.
    EXPECT_EQ(*s.value(f, {0.2, 0.3, 0.4}, Interpolation::nearest), 0.0);
    EXPECT_EQ(*s.value(f, {0.8, 0.3, 0.4}, Interpolation::nearest), 1.0);
    EXPECT_EQ(*s.value(f, {0.8, 0.7, 0.9}, Interpolation::nearest), 7.0);
    EXPECT_EQ(*s.value(f, {0.1, 0.9, 0.6}, Interpolation::nearest), 6.0);
    // Inverse distance at the centre: every corner equally far, the mean.
    EXPECT_NEAR(*s.value(f, {0.5, 0.5, 0.5}, Interpolation::inverse_distance), 3.5, kValue);
    // Elsewhere Σ vᵢ/dᵢ² / Σ 1/dᵢ² over the 8 corners (to rounding in 8-term sums).
    for (const glm::dvec3 p : {glm::dvec3(0.95, 0.95, 0.95), glm::dvec3(0.1, 0.6, 0.3)}) {
        double num = 0.0, den = 0.0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 corner((c & 1) ? 1.0 : 0.0, (c & 2) ? 1.0 : 0.0, (c & 4) ? 1.0 : 0.0);
            const double w = 1.0 / glm::dot(corner - p, corner - p);
            num += w * c;
            den += w;
        }
        EXPECT_NEAR(*s.value(f, p, Interpolation::inverse_distance), num / den, kValue);
    }
}

TEST(RectilinearSampler, NearestIsTheClosestNode) {
    // In a rectilinear cell the closest corner is the closest along each axis.
    auto grid = variable_grid();
    std::vector<float> values(grid.node_count());
    for (std::size_t n = 0; n < values.size(); ++n) values[n] = static_cast<float>(n);
    const NamedField& f = grid.add_field("id", values);
    const RectilinearSampler s(grid);
    const GridDims d = grid.dims();
    std::mt19937 rng(13);
    const glm::dvec3 lo = grid.bounds_min(), hi = grid.bounds_max();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 1000; ++n) {
        const glm::dvec3 p = lo + glm::dvec3(u(rng), u(rng), u(rng)) * (hi - lo);
        double best = std::numeric_limits<double>::infinity();
        std::size_t closest = 0;
        for (std::size_t k = 0; k < d.nz; ++k)
            for (std::size_t j = 0; j < d.ny; ++j)
                for (std::size_t i = 0; i < d.nx; ++i) {
                    const glm::dvec3 q = grid.node_position(i, j, k) - p;
                    if (glm::dot(q, q) < best) best = glm::dot(q, q), closest = grid.node_index(i, j, k);
                }
        EXPECT_EQ(*s.value(f, p, Interpolation::nearest), static_cast<double>(closest))
            << p.x << " " << p.y << " " << p.z;
    }
}

TEST(RectilinearSampler, CellTouchingAnEmptyNodeHasNoValue) {
    auto grid = RectilinearGrid::uniform({5, 4, 3}, glm::dvec3(0.0), glm::dvec3(1.0));
    NamedField& f = fill(grid, "v", linear);
    const std::size_t empty = grid.node_index(2, 1, 1);
    grid.set_valid(empty, false);
    f.values[empty] = std::numeric_limits<float>::quiet_NaN();  // as read from a file: never to be blended
    const RectilinearSampler s(grid);
    for (std::size_t k = 0; k < 2; ++k)
        for (std::size_t j = 0; j < 3; ++j)
            for (std::size_t i = 0; i < 4; ++i) {
                const bool touches = (i == 1 || i == 2) && (j == 0 || j == 1) && (k == 0 || k == 1);
                const glm::dvec3 inside(i + 0.3, j + 0.6, k + 0.45);
                EXPECT_EQ(s.cell_is_valid(s.locate(inside)), !touches) << i << "," << j << "," << k;
                for (Interpolation m : kMethods) {
                    const auto v = s.value(f, inside, m);
                    if (touches) {
                        EXPECT_FALSE(v.has_value()) << to_string(m) << " cell " << i << "," << j << "," << k;
                    } else {
                        ASSERT_TRUE(v.has_value()) << to_string(m) << " cell " << i << "," << j << "," << k;
                        EXPECT_TRUE(std::isfinite(*v));
                        if (m == Interpolation::trilinear) {
                            EXPECT_NEAR(*v, linear(inside), kValue);
                        }
                    }
                }
            }
    // The empty node's own position lies only in cells that touch it.
    EXPECT_FALSE(s.value(f, grid.node_position(2, 1, 1), Interpolation::nearest).has_value());
    // Every node is valid again: every cell has a value.
    grid.set_valid(empty, true);
    f.values[empty] = static_cast<float>(linear(grid.node_position(2, 1, 1)));
    const RectilinearSampler all(grid);
    EXPECT_NEAR(*all.value(f, {2.3, 1.6, 1.45}, Interpolation::trilinear), linear({2.3, 1.6, 1.45}), kValue);
}

TEST(RectilinearSampler, SinglePlaneAxes) {
    // A line of nodes along x; y and z are single planes.
    RectilinearGrid grid({0.0, 1.0, 3.0}, {5.0}, {-2.0});
    const NamedField& f = grid.add_field("v", {2.0f, 4.0f, -4.0f});
    const RectilinearSampler s(grid);
    const CellLocation c = s.locate({2.0, 9.0, -7.0});
    EXPECT_EQ(c.i, 1u);
    EXPECT_EQ(c.j, 0u);
    EXPECT_EQ(c.k, 0u);
    EXPECT_NEAR(c.local.x, 0.5, kLocal);
    EXPECT_EQ(c.local.y, 0.0);
    EXPECT_EQ(c.local.z, 0.0);
    // Off the single planes the point is clamped onto them.
    EXPECT_NEAR(*s.value(f, {2.0, 9.0, -7.0}, Interpolation::trilinear), 0.0, kValue);
    EXPECT_NEAR(*s.value(f, {0.25, 5.0, -2.0}, Interpolation::trilinear), 2.5, kValue);
    EXPECT_EQ(*s.value(f, {0.25, 5.0, -2.0}, Interpolation::nearest), 2.0);
    EXPECT_EQ(*s.value(f, {2.5, 0.0, 0.0}, Interpolation::nearest), -4.0);
    // Inverse distance on a line: weights 1/d² of the two ends.
    const double d0 = 0.25, d1 = 0.75;
    const double idw = (2.0 / (d0 * d0) + 4.0 / (d1 * d1)) / (1.0 / (d0 * d0) + 1.0 / (d1 * d1));
    EXPECT_NEAR(*s.value(f, {0.25, 5.0, -2.0}, Interpolation::inverse_distance), idw, kValue);
    EXPECT_NEAR(*s.value(f, {0.25, -3.0, 8.0}, Interpolation::inverse_distance), idw,
                kValue);  // off the planes
    for (std::size_t i = 0; i < 3; ++i)
        for (Interpolation m : kMethods)
            EXPECT_EQ(*s.value(f, grid.node_position(i, 0, 0), m), f.values[i]) << to_string(m) << " " << i;

    // A plane of nodes (nz = 1) with an empty node.
    auto sheet = RectilinearGrid::uniform({3, 3, 1}, glm::dvec3(0.0), glm::dvec3(1.0));
    NamedField& g = fill(sheet, "v", linear);
    sheet.set_valid(sheet.node_index(0, 0, 0), false);
    const RectilinearSampler ss(sheet);
    EXPECT_FALSE(ss.value(g, {0.5, 0.5, 0.0}, Interpolation::trilinear).has_value());
    EXPECT_NEAR(*ss.value(g, {1.5, 0.5, 0.0}, Interpolation::trilinear), linear({1.5, 0.5, 0.0}), kValue);
    EXPECT_NEAR(*ss.value(g, {1.5, 1.5, 3.0}, Interpolation::trilinear), linear({1.5, 1.5, 0.0}), kValue);

    // A single node: its value everywhere.
    RectilinearGrid one({1.0}, {2.0}, {3.0});
    const NamedField& h = one.add_field("v", {6.5f});
    const RectilinearSampler so(one);
    for (Interpolation m : kMethods) {
        EXPECT_EQ(*so.value(h, {1.0, 2.0, 3.0}, m), 6.5) << to_string(m);
        EXPECT_EQ(*so.value(h, {-4.0, 0.0, 9.0}, m), 6.5) << to_string(m);
    }
}

}  // namespace
}  // namespace hexray

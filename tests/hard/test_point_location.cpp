// The hard cases of point location (R §5): the greedy walk's wrong local
// minimum (R's Figure 1), collapsed cells at a sphere's poles, points on
// shared faces, edges and vertices, and R's own blunt fin.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "grid/derived_fields.h"
#include "io/plot3d_file.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

using test::point_in_cell;

constexpr double kDegree = std::numbers::pi / 180.0;

// R's Figure 1 in 3D: a thick C, i round from 20° to 340°, j outwards from
// r = 1 to 2, k along z. Its two arms' tips face each other across a gap:
// from the upper tip, the nodes nearest a point in the lower tip are the
// upper tip's own inner ones, so the walk stops there, a local minimum of
// the distance, with the point in none of the cells around it.
std::shared_ptr<CurvilinearGrid> c_shaped_block() {
    return test::grid_from(
        GridDims{33, 5, 3},
        [](std::size_t i, std::size_t j, std::size_t k) {
            const double theta = (20.0 + 10.0 * static_cast<double>(i)) * kDegree;
            const double r = 1.0 + 0.25 * static_cast<double>(j);
            return glm::dvec3(r * std::cos(theta), r * std::sin(theta), 0.5 * static_cast<double>(k));
        },
        [](const glm::dvec3& p) { return p.x + 2.0 * p.y + 3.0 * p.z; });
}

TEST(PointLocationHard, WalkStoppedAtAWrongLocalMinimumIsAnsweredByTheFallback) {
    const auto grid = c_shaped_block();
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", Interpolation::isoparametric);
    const BlockCells& cells = sampler.cells(0);
    const glm::dvec3 upper_tip = point_in_cell(*grid, 0, 2, 0, glm::dvec3(0.5));
    const glm::dvec3 lower_tip = point_in_cell(*grid, 31, 2, 0, glm::dvec3(0.5));  // at 335°
    // The situation: the walk from the upper tip ends on the upper arm
    // (i = 0), far in index space from the cell holding the point, and no
    // cell around that node holds it.
    const PointLocator locator(cells);
    const CellIndex stop = locator.walk_to_nearest_node({0, 2, 0}, lower_tip);
    EXPECT_EQ(stop.i, 0u);
    EXPECT_EQ(stop.j, 1u);
    double nearest_overall = 1e300;
    for (const auto& q : grid->points()) nearest_overall = std::min(nearest_overall, glm::length(q - lower_tip));
    EXPECT_GT(glm::length(grid->point(stop.i, stop.j, stop.k) - lower_tip), 2.0 * nearest_overall)
        << "a local minimum, not the nearest node";

    LocatorHint hint;
    ASSERT_TRUE(sampler.locate(upper_tip, hint));  // no previous answer: the fallback
    EXPECT_EQ(hint.previous.cell, cells.cell_id({0, 2, 0}));
    const LocationCounts before = sampler.location_counts();
    const auto found = sampler.locate(lower_tip, hint);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->cell, cells.cell_id({31, 2, 0}));
    EXPECT_NEAR(glm::length(found->local - glm::dvec3(0.5)), 0.0, 1e-9);
    const LocationCounts after = sampler.location_counts();
    EXPECT_EQ(after.fallback, before.fallback + 1) << "the fallback answered";
    EXPECT_EQ(after.walk, before.walk);
    // From there on the walk answers again.
    ASSERT_TRUE(sampler.locate(point_in_cell(*grid, 30, 3, 1, {0.2, 0.9, 0.4}), hint));
    EXPECT_EQ(sampler.location_counts().walk, after.walk + 1);
    EXPECT_NEAR(*sampler.value(lower_tip, hint), lower_tip.x + 2.0 * lower_tip.y + 3.0 * lower_tip.z, 1e-5);
}

TEST(PointLocationHard, PointsInTheGapOfTheCAreOutside) {
    const auto grid = c_shaped_block();
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", Interpolation::trilinear);
    LocatorHint hint;
    ASSERT_TRUE(sampler.locate(point_in_cell(*grid, 0, 2, 0, glm::dvec3(0.5)), hint));
    EXPECT_FALSE(sampler.locate({1.5, 0.0, 0.5}, hint)) << "on the x axis, between the tips";
    EXPECT_FALSE(sampler.locate({0.0, 0.0, 0.5}, hint)) << "inside the C's hollow";
    EXPECT_EQ(sampler.location_counts().outside, 2u);
}

TEST(PointLocationHard, CollapsedPoleCellsHoldTheAxisWhereverTheWalkStarts) {
    // spherical_shells collapses every cell at its poles (i = 0, i = nx − 2)
    // onto the z axis; there Newton's Jacobian is singular.
    const auto g = make_curvilinear({"spherical_shells", GridDims{9, 17, 4}});
    for (Interpolation method : {Interpolation::isoparametric, Interpolation::inverse_distance}) {
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", method);
        const BlockCells& cells = sampler.cells(0);
        for (const glm::dvec3 p : {glm::dvec3(0, 0, 2.5), glm::dvec3(0, 0, -1.25), glm::dvec3(0, 0, 3.0)}) {
            std::optional<std::uint32_t> first;
            for (std::size_t j : {0u, 5u, 15u}) {  // hints round the pole, then one from the far side
                LocatorHint hint;
                hint.has_previous = true;
                hint.previous.cell = cells.cell_id({p.z > 0 ? 0u : 7u, j, 1});
                const auto at = sampler.locate(p, hint);
                ASSERT_TRUE(at) << p.z << " from j " << j;
                if (!first) first = at->cell;
                EXPECT_EQ(at->cell, *first) << "one cell whichever way it was reached";
                const double v = *sampler.value(p, hint);
                EXPECT_GE(v, 1.0);
                EXPECT_LE(v, 4.0);
            }
            const CellIndex c = cells.cell_index(*first);
            EXPECT_TRUE(c.i == 0 || c.i == 7) << "a pole cell";
            EXPECT_EQ(c.j, 0u) << "the lowest of the cells round the axis";
        }
        // Near the axis, but off it: Newton works in the wedge, and the
        // isoparametric value of r = |p| is close to |p|.
        LocatorHint hint;
        const glm::dvec3 near_axis(0.01, 0.02, 2.5);
        const auto v = sampler.value(near_axis, hint);
        ASSERT_TRUE(v);
        EXPECT_NEAR(*v, glm::length(near_axis), 0.05);
    }
}

TEST(PointLocationHard, SharedFacesEdgesAndVerticesGiveOneValueFromEitherSide) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{17, 7, 4}});
    const std::vector<glm::dvec3> points{
        g.grid.point(5, 3, 2),                                  // a vertex of 8 cells
        point_in_cell(g.grid, 5, 3, 1, {0.0, 0.0, 0.35}),       // an edge of 4
        point_in_cell(g.grid, 5, 3, 1, {0.6, 0.0, 0.35}),       // a face of 2
        point_in_cell(g.grid, 0, 3, 1, {0.0, 0.25, 0.35}),      // the seam: a face whose cells' ids are far apart
    };
    for (Interpolation method : {Interpolation::nearest, Interpolation::inverse_distance, Interpolation::trilinear,
                                 Interpolation::isoparametric}) {
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", method);
        const BlockCells& cells = sampler.cells(0);
        for (const glm::dvec3& p : points) {
            std::optional<PointLocation> first;
            std::optional<double> first_value;
            for (std::size_t k = 0; k <= 2; ++k)
                for (std::size_t j = 2; j <= 3; ++j)
                    for (std::size_t i : {0u, 4u, 5u, 15u}) {
                        LocatorHint hint;
                        hint.has_previous = true;
                        hint.previous.cell = cells.cell_id({i, j, k});
                        const auto at = sampler.locate(p, hint);
                        ASSERT_TRUE(at);
                        const double v = *sampler.value(p, hint);
                        if (!first) {
                            first = at;
                            first_value = v;
                        }
                        EXPECT_EQ(at->cell, first->cell) << to_string(method);
                        EXPECT_NEAR(v, *first_value, 1e-12) << to_string(method);
                    }
        }
    }
    // Isoparametric interpolation is C0: either cell of a face gives the same value there.
    const CurvilinearSampler iso({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    const BlockCells& cells = iso.cells(0);
    const glm::dvec3 face = points[2];  // between cells (5, 2, 1) and (5, 3, 1)
    EXPECT_NEAR(iso.cell_value(0, cells.cell_id({5, 2, 1}), face, 0), iso.cell_value(0, cells.cell_id({5, 3, 1}), face, 0),
                1e-9);
}

TEST(PointLocationHard, BluntFinAtRsInterpolateOneBoxMatchesVtksProbe) {
    // R's Interpolate-1: the blunt fin's own 40 × 32 × 32 nodes over its
    // bounding box, first and last planes on its faces. VTK 9.1's probe
    // (vtkResampleToImage) gives min/max 0.3951/3.2375 of the density there.
    namespace fs = std::filesystem;
    const fs::path data = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
    if (!fs::exists(data / "bluntfinxyz.bin")) GTEST_SKIP() << "skipped: " << data << " is absent";
    auto grid_file = read_plot3d_grid(data / "bluntfinxyz.bin");
    CurvilinearGrid& grid = grid_file.blocks.at(0);
    const std::vector<GridDims> dims{grid.dims()};
    const auto q = read_plot3d_solution(data / "bluntfinq.bin", dims);
    grid.add_field("density", derive_field("density", grid, q.blocks.at(0), GasConstants{}));
    const CurvilinearSampler sampler({{&grid, std::nullopt}}, "density", Interpolation::isoparametric);
    const glm::dvec3 lo = sampler.bounds_min(), hi = sampler.bounds_max();
    const GridDims out{40, 32, 32};
    double least = 1e300, most = -1e300;
    std::size_t valid = 0;
    LocatorHint hint;
    for (std::size_t k = 0; k < out.nz; ++k)
        for (std::size_t j = 0; j < out.ny; ++j)
            for (std::size_t i = 0; i < out.nx; ++i) {
                const glm::dvec3 f(static_cast<double>(i) / (out.nx - 1), static_cast<double>(j) / (out.ny - 1),
                                   static_cast<double>(k) / (out.nz - 1));
                if (const auto v = sampler.value(lo + f * (hi - lo), hint)) {
                    least = std::min(least, *v);
                    most = std::max(most, *v);
                    ++valid;
                }
            }
    const LocationCounts counts = sampler.location_counts();
    RecordProperty("walk", std::to_string(counts.walk));
    RecordProperty("fallback", std::to_string(counts.fallback));
    RecordProperty("outside", std::to_string(counts.outside));
    std::printf("blunt fin 40x32x32: min %.4f max %.4f valid %zu; walk %llu fallback %llu outside %llu\n", least, most,
                valid, static_cast<unsigned long long>(counts.walk), static_cast<unsigned long long>(counts.fallback),
                static_cast<unsigned long long>(counts.outside));
    EXPECT_NEAR(least, 0.3951, 2e-3);
    EXPECT_NEAR(most, 3.2375, 2e-3);
    EXPECT_EQ(counts.walk + counts.fallback, valid);
}

}  // namespace
}  // namespace hexray

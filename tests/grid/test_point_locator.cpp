// PointLocator: R §5's greedy walk, the bins behind it, and the one-cell rule
// for points on shared faces, edges and vertices.

#include <gtest/gtest.h>

#include <random>

#include "grid/curvilinear_generators.h"
#include "grid/point_locator.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

using test::point_in_cell;

// The lowest-numbered usable cell that holds p, by testing every cell.
std::optional<std::uint32_t> brute_force(const BlockCells& cells, const glm::dvec3& p) {
    for (std::uint32_t c = 0; c < cells.cell_count(); ++c) {
        InversionHint hint;
        if (cells.usable(c) && cells.contains(c, p, hint)) return c;
    }
    return std::nullopt;
}

TEST(PointLocator, GreedyWalkReachesTheNearestNodeOfAConvexGrid) {
    const auto g = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    const glm::dvec3 p = g.grid.point(6, 2, 5) + glm::dvec3(0.01, -0.01, 0.005);
    const CellIndex node = locator.walk_to_nearest_node({0, 8, 0}, p);
    EXPECT_EQ(node.i, 6u);
    EXPECT_EQ(node.j, 2u);
    EXPECT_EQ(node.k, 5u);
}

TEST(PointLocator, WalkStaysInsideTheCarvesNodes) {
    const auto g = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, CellRange{2, 5, 0, 8, 0, 8});
    const PointLocator locator(cells);
    const CellIndex node = locator.walk_to_nearest_node({3, 4, 4}, g.grid.point(8, 4, 4));
    EXPECT_EQ(node.i, 5u) << "the carve's last node plane";
}

TEST(PointLocator, AgreesWithTestingEveryCellWhereverItStarts) {
    for (const char* name : {"warped_box", "o_grid_cylinder"}) {
        const auto g = make_curvilinear({name, GridDims{17, 9, 5}});
        const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
        const PointLocator locator(cells);
        std::mt19937 random(3);
        std::uniform_int_distribution<std::uint32_t> any_cell(0, static_cast<std::uint32_t>(cells.cell_count() - 1));
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const glm::dvec3 lo = g.grid.bounds_min(), hi = g.grid.bounds_max();
        std::size_t walked = 0;
        for (int n = 0; n < 300; ++n) {
            const glm::dvec3 p = lo + (hi - lo) * glm::dvec3(unit(random), unit(random), unit(random));
            const auto expected = brute_force(cells, p);
            const auto found = locator.locate(p, any_cell(random), InversionHint{});
            ASSERT_EQ(found.has_value(), expected.has_value()) << name << " point " << n;
            if (!found) continue;
            EXPECT_EQ(found->cell, *expected) << name << " point " << n;
            walked += found->path == LocatorPath::walk;
        }
        EXPECT_GT(walked, 100u) << name << ": the walk answers most points, even from a random start";
    }
}

TEST(PointLocator, WithoutAPreviousAnswerTheBinsAnswer) {
    const auto g = make_curvilinear({"warped_box", GridDims{5, 5, 5}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    EXPECT_FALSE(locator.bins_built());
    const auto found = locator.locate(point_in_cell(g.grid, 1, 2, 3, glm::dvec3(0.5)), std::nullopt, {});
    ASSERT_TRUE(found);
    EXPECT_EQ(found->cell, cells.cell_id({1, 2, 3}));
    EXPECT_EQ(found->path, LocatorPath::fallback);
    EXPECT_TRUE(locator.bins_built());
}

// build_bins ahead of the points (a resample, before its parallel loop):
// built then, and the first point's answer is the one without it.
TEST(PointLocator, BinsBuiltAheadGiveTheFirstPointsAnswer) {
    const auto g = make_curvilinear({"warped_box", GridDims{5, 5, 5}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator ahead(cells), lazy(cells);
    ahead.build_bins();
    EXPECT_TRUE(ahead.bins_built());
    EXPECT_FALSE(lazy.bins_built());
    const glm::dvec3 p = point_in_cell(g.grid, 3, 1, 2, {0.2, 0.7, 0.4});
    const auto a = ahead.locate(p, std::nullopt, {}), l = lazy.locate(p, std::nullopt, {});
    ASSERT_TRUE(a && l);
    EXPECT_EQ(a->cell, l->cell);
    EXPECT_EQ(a->at.local, l->at.local);
    EXPECT_EQ(a->cell, cells.cell_id({3, 1, 2}));
}

// A block without usable cells has no bins to build (and locates nothing).
TEST(PointLocator, BuildingBinsOfABlockWithoutUsableCellsBuildsNone) {
    auto g = make_curvilinear({"warped_box", GridDims{3, 3, 3}});
    g.grid.set_iblank(std::vector<std::int32_t>(g.grid.node_count(), 0));
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    ASSERT_EQ(cells.usable_cell_count(), 0U);
    const PointLocator locator(cells);
    locator.build_bins();
    EXPECT_FALSE(locator.bins_built());
    EXPECT_FALSE(locator.locate(g.grid.point(1, 1, 1), std::nullopt, {}));
}

TEST(PointLocator, PointsOnSharedVerticesEdgesAndFacesBelongToTheLowestCell) {
    const auto g = make_curvilinear({"warped_box", GridDims{6, 6, 6}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    struct Case {
        const char* what;
        glm::dvec3 p;
        CellIndex owner;  // the lowest of the cells sharing it
    };
    const std::vector<Case> cases{
        {"vertex", g.grid.point(2, 3, 2), {1, 2, 1}},
        {"edge along i", point_in_cell(g.grid, 2, 3, 2, {0.4, 0.0, 0.0}), {2, 2, 1}},
        {"edge along k", point_in_cell(g.grid, 2, 3, 2, {0.0, 0.0, 0.7}), {1, 2, 2}},
        {"face j", point_in_cell(g.grid, 2, 3, 2, {0.3, 0.0, 0.6}), {2, 2, 2}},
        {"face i", point_in_cell(g.grid, 2, 3, 2, {0.0, 0.8, 0.1}), {1, 3, 2}},
    };
    for (const Case& c : cases) {
        // Start from every cell of the 4³ block around the point: one answer.
        for (std::size_t k = 1; k <= 3; ++k)
            for (std::size_t j = 1; j <= 4; ++j)
                for (std::size_t i = 1; i <= 3; ++i) {
                    const auto found = locator.locate(c.p, cells.cell_id({i, j, k}), InversionHint{});
                    ASSERT_TRUE(found) << c.what;
                    EXPECT_EQ(found->cell, cells.cell_id(c.owner)) << c.what << " from " << i << "," << j << "," << k;
                }
    }
}

TEST(PointLocator, PointsOnASeamBelongToTheLowestCellOnEitherSide) {
    // The O-grid's seam: node i = nx − 1 repeats node i = 0, so cells i = 0
    // and i = nx − 2 share a face whose ids are not neighbours.
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{17, 6, 3}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    const glm::dvec3 p = point_in_cell(g.grid, 0, 2, 1, {0.0, 0.5, 0.5});
    for (std::uint32_t start : {cells.cell_id({0, 2, 1}), cells.cell_id({15, 2, 1}), cells.cell_id({14, 3, 0})}) {
        const auto found = locator.locate(p, start, {});
        ASSERT_TRUE(found);
        EXPECT_EQ(found->cell, cells.cell_id({0, 2, 1})) << "from " << start;
    }
}

TEST(PointLocator, AFlattenedCellYieldsItsFaceToTheCellBesideIt) {
    // The lower of two stacked cells pressed flat: on the plane both hold
    // the point, the flat one only by the exact test; the one with local
    // coordinates answers, from either start.
    const auto grid = test::flattened_cell_under_a_unit_cell();
    const BlockCells cells(*grid, {&grid->field("value")}, std::nullopt);
    const PointLocator locator(cells);
    for (std::optional<std::uint32_t> start : {std::optional<std::uint32_t>(0u), std::optional<std::uint32_t>(1u),
                                               std::optional<std::uint32_t>()}) {
        const auto found = locator.locate({0.25, 0.5, 0.0}, start, {});
        ASSERT_TRUE(found);
        EXPECT_EQ(found->cell, 1u);
        ASSERT_TRUE(found->at.local);
    }
}

// Output rows along x through the grid's bounds, as a resampling visits them.
template <class Visit>
void along_rows(const CurvilinearGrid& g, std::size_t n, Visit&& visit) {
    const glm::dvec3 lo = g.bounds_min(), hi = g.bounds_max();
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < 3 * n; ++i) {
                const glm::dvec3 f(double(i) / double(3 * n - 1), (double(j) + 0.37) / double(n),
                                   (double(k) + 0.61) / double(n));
                visit(lo + (hi - lo) * f, i == 0);
            }
}

TEST(PointLocator, StepWithinGivesTheGeneralLocatorsCellAndNewtonsCoordinatesAlongRows) {
    for (const char* name : {"warped_box", "o_grid_cylinder"}) {
        const auto g = make_curvilinear({name, GridDims{17, 9, 7}});
        const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
        const PointLocator locator(cells);
        CellWalk walk;
        std::size_t fast = 0, points = 0;
        double worst = 0.0;
        along_rows(g.grid, 14, [&](const glm::dvec3& p, bool row_start) {
            ++points;
            // The general answer, from no previous cell (the bins): cold Newton.
            const auto general = locator.locate(p, std::nullopt, {});
            if (const auto found = row_start ? std::nullopt : locator.step_within(p, walk)) {
                ++fast;
                ASSERT_TRUE(general) << name << " point " << points;
                EXPECT_EQ(found->cell, general->cell) << name << " point " << points;
                ASSERT_TRUE(found->at.local && general->at.local);
                worst = std::max(worst, glm::length(*found->at.local - *general->at.local));
                EXPECT_EQ(walk.cell, found->cell);
                return;
            }
            if (general) locator.move_walk(walk, general->cell, general->hint);
        });
        EXPECT_GT(fast, points / 2) << name << ": most points of a row are answered by the fast path";
        // Newton stops within 1e-10 of the cell's size from either start;
        // warm and cold agree far closer than anything a float output shows.
        EXPECT_LT(worst, 1e-9) << name;
    }
}

TEST(PointLocator, StepWithinLeavesPointsOnSharedFacesToTheOneCellRule) {
    const auto g = make_curvilinear({"warped_box", GridDims{6, 6, 6}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    // A row of points on the face j = 3 between cells j = 2 and j = 3,
    // entered from the upper cell: the face belongs to the lower one.
    CellWalk walk;
    const auto start = locator.locate(point_in_cell(g.grid, 0, 3, 2, {0.5, 0.5, 0.5}), std::nullopt, {});
    ASSERT_TRUE(start);
    locator.move_walk(walk, start->cell, start->hint);
    for (std::size_t i = 0; i < 5; ++i)
        for (double x : {0.25, 0.5, 0.75}) {
            const glm::dvec3 p = point_in_cell(g.grid, i, 3, 2, {x, 0.0, 0.4});
            EXPECT_FALSE(locator.step_within(p, walk)) << "cell " << i << " at " << x;
            const auto owner = locator.locate(p, walk.cell, walk.hint);
            ASSERT_TRUE(owner);
            EXPECT_EQ(owner->cell, cells.cell_id({i, 2, 2}));
            locator.move_walk(walk, owner->cell, owner->hint);
        }
    // Strictly inside again: the fast path answers.
    const auto inside = locator.step_within(point_in_cell(g.grid, 4, 2, 2, {0.6, 0.5, 0.4}), walk);
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->cell, cells.cell_id({4, 2, 2}));
}

TEST(PointLocator, StepWithinDeclinesAtTheBoundaryAndAfterTooManySteps) {
    const auto g = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    CellWalk walk;
    const auto start = locator.locate(point_in_cell(g.grid, 1, 4, 4, {0.5, 0.5, 0.5}), std::nullopt, {});
    ASSERT_TRUE(start);
    locator.move_walk(walk, start->cell, start->hint);
    const CellWalk before = walk;
    EXPECT_FALSE(locator.step_within({-1.5, 0.0, 0.0}, walk)) << "past the block's face";
    EXPECT_FALSE(locator.step_within(point_in_cell(g.grid, 7, 4, 4, {0.5, 0.5, 0.5}), walk)) << "six cells on";
    EXPECT_EQ(walk.cell, before.cell) << "a declined point leaves the walk where it was";
    const auto near = locator.step_within(point_in_cell(g.grid, 3, 4, 4, {0.5, 0.5, 0.5}), walk);
    ASSERT_TRUE(near) << "two cells on";
    EXPECT_EQ(near->cell, cells.cell_id({3, 4, 4}));
}

TEST(PointLocator, StepWithinRemembersTheRowsLastPointInTheSameCell) {
    const auto g = make_curvilinear({"warped_box", GridDims{5, 5, 5}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    CellWalk walk;
    const glm::dvec3 a = point_in_cell(g.grid, 1, 1, 1, {0.2, 0.5, 0.5});
    const auto start = locator.locate(a, std::nullopt, {});
    ASSERT_TRUE(start);
    locator.move_walk(walk, start->cell, start->hint);
    EXPECT_FALSE(walk.has_before) << "a walk moved afresh has no point before";
    const glm::dvec3 step(0.02, 0.0, 0.0);
    ASSERT_TRUE(locator.step_within(a + step, walk));
    EXPECT_TRUE(walk.has_before);
    EXPECT_EQ(walk.before_world, a);
    // Equal steps: the secant's guess; unequal ones: the tangent's. Both
    // end at Newton's coordinates.
    for (const glm::dvec3& p : {a + 2.0 * step, a + 3.5 * step, a + 4.5 * step}) {
        const auto found = locator.step_within(p, walk);
        ASSERT_TRUE(found);
        const auto cold = locator.locate(p, std::nullopt, {});
        ASSERT_TRUE(cold && cold->at.local);
        EXPECT_EQ(found->cell, cold->cell);
        EXPECT_LT(glm::length(*found->at.local - *cold->at.local), 1e-9);
    }
    // Into the next cell: no point before there.
    ASSERT_TRUE(locator.step_within(point_in_cell(g.grid, 2, 1, 1, {0.3, 0.5, 0.5}), walk));
    EXPECT_EQ(walk.cell, cells.cell_id({2, 1, 1}));
    EXPECT_FALSE(walk.has_before);
}

TEST(PointLocator, PointsOutsideEveryCellAreOutside) {
    auto g = make_curvilinear({"warped_box", GridDims{5, 5, 5}});
    std::vector<std::int32_t> iblank(g.grid.node_count(), 1);
    iblank[g.grid.node_index(2, 2, 2)] = 0;  // the 8 central cells become a hole
    g.grid.set_iblank(iblank);
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const PointLocator locator(cells);
    const std::uint32_t start = cells.cell_id({0, 0, 0});
    EXPECT_FALSE(locator.locate(g.grid.point(2, 2, 2), start, {})) << "the hole's centre";
    EXPECT_FALSE(locator.locate(point_in_cell(g.grid, 1, 2, 2, {0.6, 0.3, 0.2}), start, {}));
    EXPECT_TRUE(locator.locate(point_in_cell(g.grid, 0, 2, 2, {0.6, 0.3, 0.2}), start, {}));
    EXPECT_FALSE(locator.locate({1.01, 0.0, 0.0}, start, {})) << "past the box's plane x = 1";
    EXPECT_FALSE(locator.locate({0.0, 0.0, std::nan("")}, start, {}));
}

}  // namespace
}  // namespace hexray

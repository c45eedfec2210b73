// BlockCells: which cells of a block take part, and whether a point is in one.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "grid/block_cells.h"
#include "grid/curvilinear_generators.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

using test::point_in_cell;

GeneratedCurvilinear warped(std::size_t n) { return make_curvilinear({"warped_box", GridDims{n, n, n}}); }

TEST(BlockCells, BlankedNodesNonFiniteValuesAndTheCarveRemoveCells) {
    auto g = warped(5);  // 4³ cells
    CurvilinearGrid& grid = g.grid;
    std::vector<std::int32_t> iblank(grid.node_count(), 1);
    iblank[grid.node_index(0, 0, 0)] = 0;  // only cell 0 touches node 0
    grid.set_iblank(iblank);
    std::vector<float> other(grid.node_count(), 1.0f);
    other[grid.node_index(4, 4, 4)] = std::numeric_limits<float>::quiet_NaN();  // only the last cell touches it
    grid.add_field("other", other);
    const BlockCells one(grid, {&grid.field("value")}, std::nullopt);
    EXPECT_EQ(one.cell_count(), 64u);
    EXPECT_EQ(one.usable_cell_count(), 63u);
    EXPECT_FALSE(one.usable(0));
    EXPECT_TRUE(one.usable(63));
    const BlockCells two(grid, {&grid.field("value"), &grid.field("other")}, std::nullopt);
    EXPECT_EQ(two.usable_cell_count(), 62u);
    EXPECT_FALSE(two.usable(63));
    const BlockCells carved(grid, {&grid.field("value")}, CellRange{1, 3, 0, 4, 2, 3});
    EXPECT_EQ(carved.usable_cell_count(), 2u * 4u * 1u);
    EXPECT_FALSE(carved.usable(carved.cell_id({0, 0, 2})));
    EXPECT_TRUE(carved.usable(carved.cell_id({2, 3, 2})));
    EXPECT_FALSE(carved.usable(carved.cell_id({2, 3, 3})));
    // The carve's bounds: those of its cells' nodes, i 1..3, j 0..4, k 2..3.
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::size_t k = 2; k <= 3; ++k)
        for (std::size_t j = 0; j <= 4; ++j)
            for (std::size_t i = 1; i <= 3; ++i) {
                lo = glm::min(lo, grid.point(i, j, k));
                hi = glm::max(hi, grid.point(i, j, k));
            }
    EXPECT_EQ(carved.bounds_min(), lo);
    EXPECT_EQ(carved.bounds_max(), hi);
}

TEST(BlockCells, AnEmptyOrOversizedCarveIsAnInputError) {
    auto g = warped(5);
    const std::vector<const NamedField*> fields{&g.grid.field("value")};
    try {
        BlockCells(g.grid, fields, CellRange{0, 4, 2, 2, 0, 4});
        FAIL() << "an empty j range was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("the j range 2:2 is empty or past the block's cells (expected a0 < a1 <= 4)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(BlockCells(g.grid, fields, CellRange{0, 5, 0, 4, 0, 4}), InputError);
    EXPECT_NO_THROW(BlockCells(g.grid, fields, CellRange{3, 4, 3, 4, 3, 4}));
}

TEST(BlockCells, ContainsFindsLocalCoordinatesInsideAndRejectsOutside) {
    auto g = warped(6);
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const glm::dvec3 l(0.3, 0.6, 0.2);
    const std::uint32_t id = cells.cell_id({2, 1, 3});
    InversionHint hint;
    const auto in = cells.contains(id, point_in_cell(g.grid, 2, 1, 3, l), hint);
    ASSERT_TRUE(in && in->local);
    EXPECT_NEAR(glm::length(*in->local - l), 0.0, 1e-9);
    InversionHint fresh;
    EXPECT_FALSE(cells.contains(id, point_in_cell(g.grid, 2, 1, 3, {1.02, 0.5, 0.5}), fresh));
    EXPECT_FALSE(cells.contains(id, point_in_cell(g.grid, 2, 1, 3, {0.5, -0.01, 0.5}), fresh));
    // Within the tolerance outside: in, clamped onto the face.
    const auto edge = cells.contains(id, point_in_cell(g.grid, 2, 1, 3, {1.0 + 1e-10, 0.5, 0.5}), fresh);
    ASSERT_TRUE(edge && edge->local);
    EXPECT_EQ(edge->local->x, 1.0);
}

TEST(BlockCells, PoleCellsAreCollapsedAndHoldTheAxis) {
    // spherical_shells: cells with i = 0 touch the pole φ = 0, where two of
    // their corners coincide on the z axis for every j.
    const auto g = make_curvilinear({"spherical_shells", GridDims{9, 17, 4}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    EXPECT_TRUE(cells.collapsed(cells.cell_id({0, 3, 1})));
    EXPECT_TRUE(cells.collapsed(cells.cell_id({7, 3, 1})));
    EXPECT_FALSE(cells.collapsed(cells.cell_id({3, 3, 1})));
    // A point on the axis between shells 2 and 3, where the Jacobian is
    // singular: Newton may land on one of its many local coordinates, or
    // fail and leave it to the exact test; either way the cell holds it.
    InversionHint hint;
    const auto in = cells.contains(cells.cell_id({0, 3, 1}), {0.0, 0.0, 2.5}, hint);
    ASSERT_TRUE(in);
    if (in->local) {
        EXPECT_NEAR(cells.map(cells.cell_id({0, 3, 1}))(*in->local).z, 2.5, 1e-9);
    }
    EXPECT_FALSE(cells.contains(cells.cell_id({0, 3, 1}), {0.0, 0.0, -2.5}, hint)) << "the other pole";

}

TEST(BlockCells, AFlattenedCellHoldsItsPlaneByTheExactTest) {
    // Two cells stacked along k, the lower one pressed flat (its k = 1 nodes
    // on its k = 0 ones): its Jacobian vanishes everywhere, Newton always
    // fails, and only the exact test can say that it holds its own plane.
    const auto grid = test::flattened_cell_under_a_unit_cell();
    const BlockCells cells(*grid, {&grid->field("value")}, std::nullopt);
    InversionHint hint;
    const auto flat = cells.contains(0, {0.25, 0.5, 0.0}, hint);
    ASSERT_TRUE(flat);
    EXPECT_FALSE(flat->local);
    EXPECT_FALSE(cells.contains(0, {0.25, 0.5, 1e-9}, hint));
    const auto above = cells.contains(1, {0.25, 0.5, 0.0}, hint);
    ASSERT_TRUE(above && above->local);
    EXPECT_EQ(above->local->z, 0.0);
}

}  // namespace
}  // namespace hexray

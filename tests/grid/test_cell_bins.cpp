// CellBins: every cell that can hold a point is among its bin's candidates.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "grid/cell_bins.h"
#include "grid/curvilinear_generators.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

TEST(CellBins, EveryCellHoldingAPointIsACandidateInAscendingOrder) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{33, 9, 4}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const CellBins bins(cells);
    EXPECT_GE(bins.bin_count(), cells.usable_cell_count() / 4);
    EXPECT_LE(bins.bin_count(), cells.usable_cell_count() * 4);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-5.2, 5.2), z(-1.1, 1.1);
    std::size_t held = 0;
    for (int n = 0; n < 400; ++n) {
        const glm::dvec3 p(u(random), u(random), z(random));
        const auto candidates = bins.candidates(p);
        EXPECT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
        for (std::uint32_t c = 0; c < cells.cell_count(); ++c) {
            InversionHint hint;
            if (!cells.usable(c) || !cells.contains(c, p, hint)) continue;
            ++held;
            EXPECT_TRUE(std::binary_search(candidates.begin(), candidates.end(), c)) << "cell " << c;
        }
    }
    EXPECT_GT(held, 200u);  // most points fall in the annulus
    EXPECT_TRUE(bins.candidates({6.0, 0.0, 0.0}).empty()) << "outside the block's bounds";
}

TEST(CellBins, SomeBoxHoldsEveryPointACellsOwnBoxHolds) {
    // An O-grid's coordinates are far from floats: the boxes kept in floats
    // must be rounded outwards (down at lo, up at hi, on either side of 0)
    // to hold the points exactly on the double boxes' faces.
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{33, 9, 4}});
    const BlockCells cells(g.grid, {&g.grid.field("value")}, std::nullopt);
    const CellBins bins(cells);
    std::size_t on_faces = 0;
    for (std::uint32_t c = 0; c < cells.cell_count(); ++c) {
        if (!cells.usable(c)) continue;
        const CellCorners corners = cells.corners(c);
        glm::dvec3 lo = corners[0], hi = corners[0];
        for (const auto& q : corners) {
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
        const double margin = kCellBoxMargin * cells.size(c);
        for (const glm::dvec3& p : {lo - margin, hi + margin, glm::dvec3(lo.x - margin, hi.y + margin, lo.z - margin)}) {
            ASSERT_TRUE(cells.box_holds(c, p));
            EXPECT_TRUE(bins.some_box_holds(p)) << "cell " << c << " at " << p.x << " " << p.y << " " << p.z;
            ++on_faces;
        }
    }
    EXPECT_GT(on_faces, 3 * 200u);
    EXPECT_FALSE(bins.some_box_holds({0.0, 0.0, 0.0})) << "inside the cylinder, in no cell's box";
    EXPECT_FALSE(bins.some_box_holds({6.0, 0.0, 0.0})) << "outside the block's bounds";
}

TEST(CellBins, CellsSpanningTheBlockKeepTheEntriesLinear) {
    // Nodes thrown at random into a cube: every cell's box is most of the
    // cube, so a bin per cell would file every cell in nearly every bin.
    std::mt19937 random(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto grid = test::grid_from(
        GridDims{16, 16, 16}, [&](std::size_t, std::size_t, std::size_t) { return glm::dvec3(u(random), u(random), u(random)); },
        [](const glm::dvec3& p) { return p.x; });
    const BlockCells cells(*grid, {&grid->field("value")}, std::nullopt);
    const CellBins bins(cells);
    EXPECT_LE(bins.entry_count(), 64 * cells.usable_cell_count() + (std::size_t{1} << 20));
    EXPECT_LT(bins.bin_count(), cells.usable_cell_count() / 8);
    const auto candidates = bins.candidates({0.5, 0.5, 0.5});
    EXPECT_GT(candidates.size(), cells.usable_cell_count() / 2) << "still every cell that can hold the point";
}

}  // namespace
}  // namespace hexray

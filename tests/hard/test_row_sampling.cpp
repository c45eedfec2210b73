// The hard cases of sampling a whole output row at once
// (CurvilinearSampler::sample_row: the walk's fast path from point to point,
// grid/row_inversion.h's chord method inside a cell): rows along shared
// faces, edges and through shared vertices inside the grid, rows that leave
// the grid and come back, and rows through collapsed cells. Each is checked
// against every point located afresh (the bins and Newton from the
// centre, no hint): the same validity, the same cell by the one-cell rule
// (the lowest cell id), the same value to Newton's tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

struct RowCheck {
    std::size_t points = 0, valid = 0;
};

// Samples `row` with sample_row (hint carried on from the rows before) and
// point by point with locate() (the same hint carried: the fast path's cells)
// and compares both with a fresh locate() at every point.
RowCheck check_row(const CurvilinearSampler& sampler, const SampleRow& row, LocatorHint& row_hint,
                   LocatorHint& point_hint, const char* what) {
    RowCheck check;
    std::vector<float> values(row.count, 0.0f);
    std::vector<std::uint8_t> valid(row.count, 0);
    sampler.sample_row(row, row_hint, values, valid);
    for (std::size_t n = 0; n < row.count; ++n) {
        const std::size_t i = row.forward ? n : row.count - 1 - n;
        const glm::dvec3 p(row.x0 + static_cast<double>(i) * row.dx, row.y, row.z);
        LocatorHint fresh;
        const auto cold = sampler.locate(p, fresh);
        const auto warm = sampler.locate(p, point_hint);
        ++check.points;
        EXPECT_EQ(valid[i] == 1, cold.has_value()) << what << ": node " << i << " at y " << row.y << " z " << row.z;
        EXPECT_EQ(warm.has_value(), cold.has_value()) << what << ": node " << i;
        if (!cold || !warm) continue;
        ++check.valid;
        EXPECT_EQ(warm->cell, cold->cell) << what << ": node " << i << " at y " << row.y << " z " << row.z;
        LocatorHint again;
        const double reference = *sampler.value(p, again);
        EXPECT_NEAR(values[i], reference, 1e-6 * std::max(1.0, std::abs(reference))) << what << ": node " << i;
    }
    return check;
}

// Cells one unit apart in y and z (the planes y = j and z = k hold their
// nodes exactly), warped along x at odd i only: an output row at integer y
// and z runs along the edges shared by four cells, at integer y alone along
// faces shared by two, and its points at even x are the grid's nodes.
std::shared_ptr<CurvilinearGrid> grid_with_planar_faces() {
    return test::grid_from(
        GridDims{9, 5, 5},
        [](std::size_t i, std::size_t j, std::size_t k) {
            const double warp = i % 2 == 1 ? 0.3 * std::sin(1.7 * static_cast<double>(j) + 0.9 * static_cast<double>(k)) : 0.0;
            return glm::dvec3(static_cast<double>(i) + warp, static_cast<double>(j), static_cast<double>(k));
        },
        [](const glm::dvec3& p) { return std::sin(p.x) + 0.5 * p.y * p.z; });
}

TEST(RowSamplingHard, RowsAlongSharedFacesEdgesAndThroughVerticesKeepTheLowestCell) {
    const auto grid = grid_with_planar_faces();
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", Interpolation::isoparametric);
    LocatorHint row_hint, point_hint;
    RowCheck all;
    std::size_t on_nodes = 0;
    for (double z : {1.0, 2.0, 2.5, 3.0})
        for (double y : {1.0, 1.5, 2.0, 3.0}) {
            // dx = 0.25 from x = 0: every fourth point at even x is a node
            // where y and z are integers.
            for (bool forward : {true, false}) {
                const RowCheck c = check_row(sampler, {0.0, 0.25, y, z, 33, forward}, row_hint, point_hint, "planar faces");
                all.points += c.points;
                all.valid += c.valid;
            }
            if (y == std::floor(y) && z == std::floor(z)) on_nodes += 5;
        }
    EXPECT_EQ(all.valid, all.points) << "every point is inside the grid (its faces included)";
    EXPECT_GT(on_nodes, 0u);
    // A node inside the grid belongs to the cell of which it is corner 7
    // (the lowest id of the 8 around it).
    LocatorHint hint;
    const auto at = sampler.locate({4.0, 2.0, 2.0}, hint);
    ASSERT_TRUE(at);
    EXPECT_EQ(at->cell, sampler.cells(0).cell_id({3, 1, 1}));
}

// R's Figure 1 again (tests/hard/test_point_location.cpp's thick C, turned
// so that its gap faces +y): rows along x above the centre cross one arm,
// the gap (outside) and the other arm.
std::shared_ptr<CurvilinearGrid> c_shaped_block() {
    constexpr double kDegree = std::numbers::pi / 180.0;
    return test::grid_from(
        GridDims{33, 5, 3},
        [](std::size_t i, std::size_t j, std::size_t k) {
            const double theta = (110.0 + 10.0 * static_cast<double>(i)) * kDegree;
            const double r = 1.0 + 0.25 * static_cast<double>(j);
            return glm::dvec3(r * std::cos(theta), r * std::sin(theta), 0.5 * static_cast<double>(k));
        },
        [](const glm::dvec3& p) { return p.x * p.x + 2.0 * p.y + 3.0 * p.z; });
}

TEST(RowSamplingHard, RowsThatLeaveTheGridAndComeBack) {
    const auto grid = c_shaped_block();
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", Interpolation::isoparametric);
    LocatorHint row_hint, point_hint;
    RowCheck all;
    std::size_t reentries = 0;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 24; ++j) {
            const SampleRow row{-2.1, 4.2 / 83.0, -2.1 + 4.2 * (j + 0.5) / 24.0, 0.05 + 0.3 * k, 84, j % 2 == 0};
            const RowCheck c = check_row(sampler, row, row_hint, point_hint, "C-shaped block");
            all.points += c.points;
            all.valid += c.valid;
            // A row through both arms, across the gap (70° to 110°) or the
            // hole (r < 1): inside, outside, inside again.
            std::vector<float> values(row.count, 0.0f);
            std::vector<std::uint8_t> valid(row.count, 0);
            LocatorHint h;
            sampler.sample_row(row, h, values, valid);
            int runs = 0;
            for (std::size_t i = 0; i < row.count; ++i) runs += valid[i] && (i == 0 || !valid[i - 1]);
            if (runs >= 2) ++reentries;
        }
    EXPECT_GT(all.valid, all.points / 4);
    EXPECT_LT(all.valid, all.points);
    EXPECT_GT(reentries, 40u) << "rows that leave and re-enter the grid more than once";
}

TEST(RowSamplingHard, RowsThroughCollapsedCellsAtThePoles) {
    // Spherical shells: the cells at i = 0 and the last i touch the polar
    // axis along an edge of zero length (collapsed); rows along x at small
    // y, z cross the axis's neighbourhood.
    const auto g = make_curvilinear({"spherical_shells", GridDims{17, 33, 5}});
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    std::size_t collapsed = 0;
    for (std::uint32_t c = 0; c < sampler.cells(0).cell_count(); ++c) collapsed += sampler.cells(0).collapsed(c);
    ASSERT_GT(collapsed, 0u);
    const glm::dvec3 lo = g.grid.bounds_min(), hi = g.grid.bounds_max();
    LocatorHint row_hint, point_hint;
    RowCheck all;
    for (double fz : {0.2, 0.8, 0.97})
        for (double fy : {0.5, 0.503, 0.53}) {
            // Through the middle in y and z (on or near the polar axis, which
            // runs along z) and near a pole in z.
            const SampleRow row{lo.x, (hi.x - lo.x) / 60.0, lo.y + (hi.y - lo.y) * fy, lo.z + (hi.z - lo.z) * fz, 61, fz != 0.8};
            const RowCheck c = check_row(sampler, row, row_hint, point_hint, "spherical shells");
            all.points += c.points;
            all.valid += c.valid;
        }
    EXPECT_GT(all.valid, 50u);
}

}  // namespace
}  // namespace hexray

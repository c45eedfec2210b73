// CurvilinearSampler: the four interpolations at points and in known cells,
// several blocks, carving, holes, and the location counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "support/grid_builders.h"

namespace hexray {
namespace {

using test::point_in_cell;

constexpr std::array<Interpolation, 4> kMethods{Interpolation::nearest, Interpolation::inverse_distance,
                                                Interpolation::trilinear, Interpolation::isoparametric};

double linear(const glm::dvec3& p) { return 0.75 + 0.5 * p.x - 0.25 * p.y + 0.125 * p.z; }

// The generator's grid with the linear field "linear" added.
GeneratedCurvilinear with_linear_field(const char* name, GridDims dims) {
    auto g = make_curvilinear({name, dims});
    std::vector<float> values;
    for (const auto& p : g.grid.points()) values.push_back(static_cast<float>(linear(p)));
    g.grid.add_field("linear", std::move(values));
    return g;
}

// Points of random cells at random local coordinates: inside the grid.
std::vector<glm::dvec3> points_in_cells(const CurvilinearGrid& grid, std::size_t count, unsigned seed) {
    std::mt19937 random(seed);
    const GridDims d = grid.dims();
    std::uniform_int_distribution<std::size_t> ci(0, d.nx - 2), cj(0, d.ny - 2), ck(0, d.nz - 2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<glm::dvec3> points;
    for (std::size_t n = 0; n < count; ++n)
        points.push_back(point_in_cell(grid, ci(random), cj(random), ck(random),
                                       {unit(random), unit(random), unit(random)}));
    return points;
}

TEST(CurvilinearSampler, LinearFieldsAreExactWithTrilinearAndIsoparametricOnWarpedGrids) {
    for (const char* name : {"warped_box", "o_grid_cylinder"}) {
        const auto g = with_linear_field(name, GridDims{13, 9, 5});
        for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
            const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "linear", method);
            LocatorHint hint;
            double worst = 0.0, worst_gradient = 0.0;
            for (const glm::dvec3& p : points_in_cells(g.grid, 500, 11)) {
                const auto v = sampler.value_and_gradient(p, hint);
                ASSERT_TRUE(v) << name;
                worst = std::max(worst, std::abs(v->value - linear(p)) / std::abs(linear(p)));
                worst_gradient = std::max(worst_gradient, glm::length(v->gradient - glm::dvec3(0.5, -0.25, 0.125)));
            }
            // Float node values carry 6e-8 of relative rounding; the rest is
            // the interpolant's, which must be nothing.
            EXPECT_LT(worst, 1e-6) << name << " " << to_string(method);
            EXPECT_LT(worst_gradient, 1e-4) << name << " " << to_string(method);
            // The O-grid's thin wall cells are extruded quads whose fits are
            // ill-conditioned: those fall back to isoparametric, still exact.
            if (method == Interpolation::trilinear && std::string_view(name) == "warped_box") {
                EXPECT_EQ(sampler.interpolation_counters().singular_fits.load(), 0u) << name;
            }
        }
    }
}

TEST(CurvilinearSampler, KnownCellGradientsAreTheInterpolantsOwnOrLeftToTheCaller) {
    const auto g = with_linear_field("warped_box", GridDims{6, 6, 6});
    const glm::dvec3 p = point_in_cell(g.grid, 2, 3, 1, {0.3, 0.6, 0.9});
    for (Interpolation method : kMethods) {
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "linear", method);
        const std::uint32_t cell = sampler.cells(0).cell_id({2, 3, 1});
        const auto gradient = sampler.cell_gradient(0, cell, p);
        if (method == Interpolation::nearest || method == Interpolation::inverse_distance) {
            EXPECT_FALSE(gradient) << to_string(method) << ": central differences are the caller's";
        } else {
            ASSERT_TRUE(gradient) << to_string(method);
            EXPECT_LT(glm::length(*gradient - glm::dvec3(0.5, -0.25, 0.125)), 1e-5) << to_string(method);
        }
    }
}

TEST(CurvilinearSampler, NearestOnlyEverGivesNodeValues) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{17, 9, 4}});
    const NamedField& field = g.grid.field("value");
    const std::set<double> node_values(field.values.begin(), field.values.end());
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::nearest);
    LocatorHint hint;
    std::size_t distinct = 0;
    std::set<double> seen;
    for (const glm::dvec3& p : points_in_cells(g.grid, 400, 5)) {
        const auto v = sampler.value(p, hint);
        ASSERT_TRUE(v);
        EXPECT_TRUE(node_values.count(*v)) << *v;
        distinct += seen.insert(*v).second;
    }
    EXPECT_GT(distinct, 50u);
}

TEST(CurvilinearSampler, InverseDistanceGivesTheNodeValueAtANodeExactlyIsoparametricToRounding) {
    const auto g = make_curvilinear({"warped_box", GridDims{7, 7, 7}});
    const std::size_t node = g.grid.node_index(3, 4, 2);
    const double expected = g.grid.field("value").values[node];
    LocatorHint hint;
    const CurvilinearSampler idw({{&g.grid, std::nullopt}}, "value", Interpolation::inverse_distance);
    EXPECT_EQ(idw.value(g.grid.point(node), hint), expected);
    // Newton's local coordinates are a node's to within its tolerance only.
    const CurvilinearSampler iso({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    EXPECT_NEAR(*iso.value(g.grid.point(node), hint), expected, 1e-12);
}

TEST(CurvilinearSampler, PointValuesEqualTheKnownCellValuesTheRendererTakes) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{17, 9, 4}});
    for (Interpolation method : kMethods) {
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", method);
        LocatorHint hint;
        for (const glm::dvec3& p : points_in_cells(g.grid, 200, 9)) {
            const auto at = sampler.locate(p, hint);
            ASSERT_TRUE(at);
            const auto v = sampler.value(p, hint);
            ASSERT_TRUE(v);
            // To Newton's tolerance (1e-10 of the cell's size): the point's
            // coordinates come from the chord method (grid/row_inversion.h),
            // the known cell's from Newton from the centre.
            EXPECT_NEAR(*v, sampler.cell_value(at->block, at->cell, p, 0), 1e-9) << to_string(method);
        }
    }
}

TEST(CurvilinearSampler, ASecondFieldIsSampledByIndexAndItsHolesCount) {
    auto g = make_curvilinear({"warped_box", GridDims{5, 5, 5}});
    std::vector<float> twice;
    for (float v : g.grid.field("value").values) twice.push_back(2.0f * v);
    twice[g.grid.node_index(4, 4, 4)] = std::numeric_limits<float>::infinity();
    g.grid.add_field("twice", twice);
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", "twice", Interpolation::isoparametric);
    LocatorHint hint;
    const glm::dvec3 p = point_in_cell(g.grid, 1, 2, 3, {0.2, 0.7, 0.4});
    EXPECT_NEAR(*sampler.value(p, hint, 1), 2.0 * *sampler.value(p, hint, 0), 1e-6);
    EXPECT_FALSE(sampler.value(point_in_cell(g.grid, 3, 3, 3, glm::dvec3(0.5)), hint))
        << "an infinite value of the second field makes a hole";
    EXPECT_EQ(sampler.cells(0).usable_cell_count(), 63u);
}

TEST(CurvilinearSampler, CarvedBlanksAndFarPointsAreOutsideAndCounted) {
    auto g = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    std::vector<std::int32_t> iblank(g.grid.node_count(), 1);
    iblank[g.grid.node_index(6, 6, 6)] = 0;
    g.grid.set_iblank(iblank);
    const CurvilinearSampler sampler({{&g.grid, CellRange{0, 8, 0, 8, 2, 8}}}, "value", Interpolation::isoparametric);
    LocatorHint hint;
    EXPECT_TRUE(sampler.value(point_in_cell(g.grid, 3, 3, 3, glm::dvec3(0.5)), hint));
    EXPECT_FALSE(sampler.value(point_in_cell(g.grid, 5, 6, 5, {0.9, 0.1, 0.8}), hint)) << "a blanked node's cell";
    EXPECT_FALSE(sampler.value(point_in_cell(g.grid, 3, 3, 1, glm::dvec3(0.5)), hint)) << "carved away";
    EXPECT_FALSE(sampler.value({0.0, 0.0, 1.5}, hint)) << "beyond the grid";
    const LocationCounts counts = sampler.location_counts();
    EXPECT_EQ(counts.walk + counts.fallback, 1u);
    EXPECT_EQ(counts.outside, 3u);
    // The carve's bounds: its lowest node plane is k = 2.
    EXPECT_GT(sampler.bounds_min().z, -0.8);
    EXPECT_EQ(sampler.bounds_max().z, 1.0);
}

TEST(CurvilinearSampler, ConsecutivePointsAreFoundByTheWalk) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{33, 17, 5}});
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    LocatorHint hint;
    std::size_t inside = 0;
    for (int n = 0; n <= 400; ++n) {  // a line across the annulus, the cylinder and out again
        const double t = n / 400.0;
        inside += sampler.value({-4.5 + 9.0 * t, 0.3, 0.1}, hint).has_value();
    }
    const LocationCounts counts = sampler.location_counts();
    EXPECT_EQ(counts.walk + counts.fallback, inside);
    EXPECT_GT(inside, 300u);
    EXPECT_LT(counts.fallback, 5u) << "the first point, and the first one past the cylinder";
    EXPECT_EQ(counts.outside, 401u - inside);
}

TEST(CurvilinearSampler, WhereBlocksOverlapTheFirstBlockAnswers) {
    const auto a = make_curvilinear({"warped_box", GridDims{5, 5, 5}});  // [−1, 1]³, value x + 2y + 3z
    // The second block: the same lattice shifted by 1 along x, value + 100.
    auto shifted = test::grid_from(
        GridDims{5, 5, 5}, [&](std::size_t i, std::size_t j, std::size_t k) { return a.grid.point(i, j, k) + glm::dvec3(1.0, 0, 0); },
        [](const glm::dvec3& p) { return 100.0 + (p.x - 1.0) + 2.0 * p.y + 3.0 * p.z; });
    const CurvilinearSampler sampler({{&a.grid, std::nullopt}, {shifted.get(), std::nullopt}}, "value",
                                     Interpolation::isoparametric);
    const glm::dvec3 overlap(0.5, 0.2, 0.3), second_only(1.7, 0.2, 0.3);
    LocatorHint hint;
    const auto in_second = sampler.locate(second_only, hint);
    ASSERT_TRUE(in_second);
    EXPECT_EQ(in_second->block, 1u);
    const auto in_both = sampler.locate(overlap, hint);  // the hint is in block 1 now
    ASSERT_TRUE(in_both);
    EXPECT_EQ(in_both->block, 0u);
    EXPECT_NEAR(*sampler.value(overlap, hint), 0.5 + 0.4 + 0.9, 1e-5);
    EXPECT_NEAR(*sampler.value(second_only, hint), 100.0 + 0.7 + 0.4 + 0.9, 1e-4);
    EXPECT_EQ(sampler.bounds_max().x, 2.0);
}

TEST(CurvilinearSampler, ARowsFastPathGivesTheValuesOfAFreshStartAtEveryPoint) {
    // Consecutive points along rows (the fast path, warm Newton) against
    // each point located afresh (the bins, cold Newton): same cells, so
    // the same validity, and values equal to Newton's tolerance.
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{33, 9, 4}});
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    const glm::dvec3 lo = g.grid.bounds_min(), hi = g.grid.bounds_max();
    LocatorHint row;
    std::size_t valid = 0;
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 60; ++i) {
                const glm::dvec3 p = lo + (hi - lo) * glm::dvec3(i / 59.0, (j + 0.5) / 20.0, (k + 0.5) / 5.0);
                LocatorHint fresh;
                const auto warm = sampler.value(p, row), cold = sampler.value(p, fresh);
                ASSERT_EQ(warm.has_value(), cold.has_value()) << i << "," << j << "," << k;
                if (!warm) continue;
                ++valid;
                EXPECT_NEAR(*warm, *cold, 1e-9 * std::max(1.0, std::abs(*cold)));
            }
    EXPECT_GT(valid, 3000u);
}

TEST(CurvilinearSampler, SampleRowGivesEachPointsValueInEitherDirection) {
    // A whole row at once (the resampler's loop) against each point located
    // afresh (the bins, Newton from the centre): the same validity, values
    // equal to Newton's tolerance, nodes outside left as they were.
    for (const char* name : {"warped_box", "o_grid_cylinder"}) {
        const auto g = make_curvilinear({name, GridDims{17, 9, 6}});
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
        const glm::dvec3 lo = g.grid.bounds_min() - 0.05, hi = g.grid.bounds_max() + 0.05;
        LocatorHint hint;
        std::size_t valid = 0, points = 0;
        const std::uint64_t walked_before = sampler.location_counts().walk;
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 12; ++j) {
                const SampleRow row{lo.x, (hi.x - lo.x) / 47.0, lo.y + (hi.y - lo.y) * (j + 0.31) / 12.0,
                                    lo.z + (hi.z - lo.z) * (k + 0.57) / 6.0, 48, (j + k) % 2 == 0};
                std::vector<float> values(row.count, -7.0f);
                std::vector<std::uint8_t> valid_flags(row.count, 5);
                sampler.sample_row(row, hint, values, valid_flags);
                for (std::size_t i = 0; i < row.count; ++i, ++points) {
                    LocatorHint fresh;
                    const auto cold = sampler.value({row.x0 + static_cast<double>(i) * row.dx, row.y, row.z}, fresh);
                    ASSERT_EQ(valid_flags[i] == 1, cold.has_value()) << name << " row " << j << "," << k << " node " << i;
                    if (!cold) {
                        EXPECT_EQ(valid_flags[i], 5) << "left as it was";
                        EXPECT_EQ(values[i], -7.0f);
                        continue;
                    }
                    ++valid;
                    EXPECT_NEAR(values[i], *cold, 1e-6 * std::max(1.0, std::abs(*cold))) << name << " node " << i;
                }
            }
        EXPECT_GT(valid, points / 2) << name;
        // Most of a row's points are the walk's (its fast path), counted once a row.
        EXPECT_GT(sampler.location_counts().walk - walked_before, 3 * valid / 4) << name;
    }
}

// Rows that leave the grid (its outer faces, the o-grid's hole) for runs of
// nodes: after the first node of a run, the others are rejected by the
// cell boxes alone, and still each is counted outside once, the rest walk
// or fallback, so the counts add up to the nodes.
TEST(CurvilinearSampler, SampleRowCountsEveryNodeOnceOutsideRunsIncluded) {
    for (const char* name : {"warped_box", "o_grid_cylinder"}) {
        const auto g = make_curvilinear({name, GridDims{17, 9, 6}});
        const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
        const glm::dvec3 lo = g.grid.bounds_min() - 0.3, hi = g.grid.bounds_max() + 0.3;
        LocatorHint hint;
        std::uint64_t nodes = 0, empty = 0;
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 12; ++j) {
                const SampleRow row{lo.x, (hi.x - lo.x) / 63.0, lo.y + (hi.y - lo.y) * (j + 0.31) / 12.0,
                                    lo.z + (hi.z - lo.z) * (k + 0.57) / 6.0, 64, (j + k) % 2 == 0};
                std::vector<float> values(row.count, 0.0f);
                std::vector<std::uint8_t> valid(row.count, 0);
                sampler.sample_row(row, hint, values, valid);
                nodes += row.count;
                empty += static_cast<std::uint64_t>(std::count(valid.begin(), valid.end(), 0));
            }
        const LocationCounts counts = sampler.location_counts();
        EXPECT_EQ(counts.walk + counts.fallback + counts.outside, nodes) << name;
        EXPECT_EQ(counts.outside, empty) << name;  // the field is finite: an empty node is an outside one
        EXPECT_GT(empty, nodes / 4) << name << ": runs of outside nodes along the rows";
    }
}

// prepare_location before the rows (resample's setup): the same values and
// validity as without, and it locates nothing itself (no counts).
TEST(CurvilinearSampler, PreparedLocationChangesNoValueAndCountsNothing) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{17, 9, 6}});
    const CurvilinearSampler prepared({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    const CurvilinearSampler lazy({{&g.grid, std::nullopt}}, "value", Interpolation::isoparametric);
    prepared.prepare_location();
    const LocationCounts none = prepared.location_counts();
    EXPECT_EQ(none.walk + none.fallback + none.outside, 0U);
    const glm::dvec3 lo = g.grid.bounds_min() - 0.1, hi = g.grid.bounds_max() + 0.1;
    LocatorHint hint_p, hint_l;
    for (int j = 0; j < 8; ++j) {
        const SampleRow row{lo.x, (hi.x - lo.x) / 39.0, lo.y + (hi.y - lo.y) * (j + 0.4) / 8.0, 0.5 * (lo.z + hi.z), 40,
                            j % 2 == 0};
        std::vector<float> vp(row.count, 0.0f), vl(row.count, 0.0f);
        std::vector<std::uint8_t> mp(row.count, 0), ml(row.count, 0);
        prepared.sample_row(row, hint_p, vp, mp);
        lazy.sample_row(row, hint_l, vl, ml);
        EXPECT_EQ(mp, ml) << "row " << j;
        EXPECT_EQ(vp, vl) << "row " << j;
    }
    const LocationCounts a = prepared.location_counts(), b = lazy.location_counts();
    EXPECT_EQ(a.walk, b.walk);
    EXPECT_EQ(a.fallback, b.fallback);
    EXPECT_EQ(a.outside, b.outside);
}

TEST(CurvilinearSampler, MissingFieldIsAnInputError) {
    const auto g = make_curvilinear({"warped_box", GridDims{3, 3, 3}});
    EXPECT_THROW(CurvilinearSampler({{&g.grid, std::nullopt}}, "density", Interpolation::nearest), InputError);
    EXPECT_THROW(CurvilinearSampler({{&g.grid, std::nullopt}}, "value", "density", Interpolation::nearest), InputError);
}

TEST(CurvilinearSampler, ThreadsWithTheirOwnHintsAgreeWithOneThread) {
    const auto g = make_curvilinear({"o_grid_cylinder", GridDims{33, 9, 4}});
    const CurvilinearSampler sampler({{&g.grid, std::nullopt}}, "value", Interpolation::trilinear);
    const auto points = points_in_cells(g.grid, 4000, 2);
    std::vector<double> one(points.size()), many(points.size());
    LocatorHint hint;
    for (std::size_t n = 0; n < points.size(); ++n) one[n] = sampler.value(points[n], hint).value_or(-1.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64), [&](const auto& range) {
        LocatorHint local;
        for (std::size_t n = range.begin(); n != range.end(); ++n) many[n] = sampler.value(points[n], local).value_or(-1.0);
    });
    EXPECT_EQ(one, many);
    const LocationCounts counts = sampler.location_counts();
    EXPECT_EQ(counts.walk + counts.fallback + counts.outside, 2 * points.size());
    EXPECT_EQ(counts.outside, 0u);
}

}  // namespace
}  // namespace hexray

// The resample end to end through the real CurvilinearSampler: linear fields
// exact, nearest's values, carving, the multi-block rule, and the blunt fin
// against R's Table 1 and VTK 9.1's vtkResampleToImage.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <span>
#include <utility>

#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "io/curvilinear_input.h"
#include "resample/block_choice.h"
#include "resample/resample_grid.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

struct Resampled {
    OutputBox box;
    RectilinearGrid grid;
    LocationCounts counts;
};

// What `hexray resample` does between reading and writing.
Resampled resample(const std::vector<CurvilinearGrid>& grids, const std::string& field, Interpolation method,
                   GridDims dims, std::optional<std::size_t> only = std::nullopt,
                   std::optional<NodeRanges> carve = std::nullopt, std::optional<OutputBox> box = std::nullopt) {
    const auto blocks = choose_blocks(grids, only, carve);
    const CurvilinearSampler sampler(blocks, field, method);
    const OutputBox out = box ? *box : sampled_bounds_box(sampler.bounds_min(), sampler.bounds_max(), dims, "test");
    RectilinearGrid grid = resample_grid(
        out, field, [&](const SampleRow& row, LocatorHint& h, std::span<float> values, std::span<std::uint8_t> valid) {
            sampler.sample_row(row, h, values, valid);
        });
    return {out, std::move(grid), sampler.location_counts()};
}

std::size_t valid_count(const RectilinearGrid& g) {
    std::size_t n = 0;
    for (std::uint8_t v : g.validity()) n += v;
    return n;
}

CurvilinearGrid warped_box() { return make_curvilinear({"warped_box", std::nullopt}).grid; }

TEST(CurvilinearResample, LinearFieldsComeOutExactWithTrilinearAndIsoparametric) {
    const std::vector<CurvilinearGrid> grids{warped_box()};
    for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
        SCOPED_TRACE(std::string(to_string(method)));
        const Resampled r = resample(grids, "value", method, {23, 19, 21});
        const NamedField& f = r.grid.field("value");
        double worst = 0.0;
        for (std::size_t k = 0; k < 21; ++k)
            for (std::size_t j = 0; j < 19; ++j)
                for (std::size_t i = 0; i < 23; ++i) {
                    const std::size_t n = r.grid.node_index(i, j, k);
                    if (!r.grid.is_valid(n)) continue;
                    const glm::dvec3 p = r.grid.node_position(i, j, k);
                    const double exact = p.x + 2.0 * p.y + 3.0 * p.z;  // warped_box's value
                    worst = std::max(worst, std::abs(f.values[n] - exact) / std::max(1.0, std::abs(exact)));
                }
        EXPECT_LT(worst, 1e-6);
        // The box is the grid's, whose faces are planar: all but the nodes a
        // rounding outside the upper faces lie in a cell.
        EXPECT_GE(valid_count(r.grid), 23u * 19u * 21u * 95u / 100u);
    }
}

TEST(CurvilinearResample, NearestGivesOnlyTheGridsOwnValues) {
    const std::vector<CurvilinearGrid> grids{warped_box()};
    const auto& own = grids.front().field("value").values;
    const std::set<float> values(own.begin(), own.end());
    const Resampled r = resample(grids, "value", Interpolation::nearest, {15, 15, 15});
    const NamedField& f = r.grid.field("value");
    for (std::size_t n = 0; n < f.values.size(); ++n)
        if (r.grid.is_valid(n)) {
            EXPECT_TRUE(values.count(f.values[n])) << n << " " << f.values[n];
        }
}

TEST(CurvilinearResample, CarvingShrinksTheBoxAndLeavesOtherCellsOut) {
    const std::vector<CurvilinearGrid> grids{warped_box()};
    const CurvilinearGrid& g = grids.front();
    NodeRanges carve;
    carve.axes[0] = std::array<std::size_t, 2>{2, 9};
    carve.axes[2] = std::array<std::size_t, 2>{0, 5};
    // The box of the carved nodes, found here from the nodes themselves.
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::size_t k = 0; k <= 5; ++k)
        for (std::size_t j = 0; j < g.dims().ny; ++j)
            for (std::size_t i = 2; i <= 9; ++i) {
                lo = glm::min(lo, g.point(i, j, k));
                hi = glm::max(hi, g.point(i, j, k));
            }
    const Resampled carved = resample(grids, "value", Interpolation::isoparametric, {9, 9, 9}, std::nullopt, carve);
    const OutputBox expected = sampled_bounds_box(lo, hi, {9, 9, 9}, "test");
    EXPECT_EQ(carved.box.min, expected.min);
    EXPECT_EQ(carved.box.max, expected.max);
    EXPECT_EQ(own_dims(choose_blocks(grids, std::nullopt, carve)), (GridDims{8, 17, 6}));
    // Over the whole grid's box, nodes beyond the carved nodes' extent are
    // empty, and carving only ever empties nodes.
    const OutputBox whole = make_output_box(g.bounds_min(), g.bounds_max(), {17, 17, 17}, "test");
    const Resampled r = resample(grids, "value", Interpolation::isoparametric, {17, 17, 17}, std::nullopt, carve, whole);
    const Resampled all = resample(grids, "value", Interpolation::isoparametric, {17, 17, 17}, std::nullopt,
                                   std::nullopt, whole);
    std::size_t outside_box_valid = 0;
    for (std::size_t k = 0; k < 17; ++k)
        for (std::size_t j = 0; j < 17; ++j)
            for (std::size_t i = 0; i < 17; ++i) {
                const std::size_t n = r.grid.node_index(i, j, k);
                const glm::dvec3 p = r.grid.node_position(i, j, k);
                const bool beyond = glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi));
                if (beyond && r.grid.is_valid(n)) ++outside_box_valid;
                if (r.grid.is_valid(n)) {
                    EXPECT_TRUE(all.grid.is_valid(n));  // carving only empties nodes
                }
            }
    EXPECT_EQ(outside_box_valid, 0u);
    EXPECT_LT(valid_count(r.grid), valid_count(all.grid) / 3);  // 7 of 16 cells along i, 5 of 16 along k
    EXPECT_GT(valid_count(r.grid), 0u);
}

// Two unit cubes of one cell each, the second shifted by half along x: they
// overlap in x ∈ [0.5, 1].
std::vector<CurvilinearGrid> overlapping_blocks() {
    std::vector<CurvilinearGrid> grids;
    for (int b = 0; b < 2; ++b) {
        std::vector<glm::dvec3> points;
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) points.emplace_back(0.5 * b + i, j, k);
        CurvilinearGrid g({2, 2, 2}, points);
        g.add_field("f", std::vector<float>(8, b == 0 ? 1.0f : 2.0f));
        grids.push_back(std::move(g));
    }
    return grids;
}

TEST(CurvilinearResample, WhereBlocksOverlapTheFirstInFileOrderAnswers) {
    const std::vector<CurvilinearGrid> grids = overlapping_blocks();
    // x planes 0, 0.25, ..., 1.5; the middle of y and z.
    const OutputBox box = make_output_box({0.0, 0.5, 0.5}, {1.5, 0.5, 0.5}, {7, 1, 1}, "test");
    const Resampled both = resample(grids, "f", Interpolation::trilinear, {}, std::nullopt, std::nullopt, box);
    const auto& v = both.grid.field("f").values;
    EXPECT_EQ(v, (std::vector<float>{1, 1, 1, 1, 1, 2, 2}));  // 0.5 and 0.75 and 1.0: block 0's
    const Resampled second = resample(grids, "f", Interpolation::trilinear, {}, 1, std::nullopt, box);
    EXPECT_EQ(second.grid.validity(), (std::vector<std::uint8_t>{0, 0, 1, 1, 1, 1, 1}));
    EXPECT_EQ(second.grid.field("f").values[3], 2.0f);
}

// ---- the blunt fin: R's Table 1, VTK 9.1 -----------------------------------

fs::path bluntfin() { return fs::path(HEXRAY_SHARED_DATA) / "bluntfin"; }

CurvilinearInput read_bluntfin() {
    CurvilinearInput input = read_curvilinear_input(bluntfin() / "bluntfinxyz.bin", bluntfin() / "bluntfinq.bin", {});
    provide_field(input, "density", {}, bluntfin() / "bluntfinxyz.bin");
    return input;
}

// vtkResampleToImage's origin over the blunt fin (bench/vtk_resample.py):
// the bounds' minimum nudged in by 5e-7 of the extent.
constexpr glm::dvec3 kVtkOrigin{-7.815736172071933, 4.163779259158673e-06, 2.8621256351613056e-06};

struct VtkFigures {
    GridDims dims;
    glm::dvec3 spacing;  // vtkResampleToImage's, printed by bench/vtk_resample.py
    double min, max;     // its probe's density over its valid points
    double r_min, r_max; // R's Table 1, trilinear
};

void expect_like_vtk(const VtkFigures& vtk) {
    if (!fs::exists(bluntfin() / "bluntfinxyz.bin")) GTEST_SKIP() << "blunt fin data absent (" << bluntfin() << ")";
    const CurvilinearInput input = read_bluntfin();
    const Resampled r = resample(input.blocks, "density", Interpolation::isoparametric, vtk.dims);
    // The same nodes as VTK's, to the last bit or two.
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(r.box.min[a], kVtkOrigin[a]);
        EXPECT_DOUBLE_EQ(r.box.spacing()[a], vtk.spacing[a]);
    }
    double lo = 1e300, hi = -1e300;
    const auto& v = r.grid.field("density").values;
    for (std::size_t n = 0; n < v.size(); ++n)
        if (r.grid.is_valid(n)) lo = std::min(lo, double(v[n])), hi = std::max(hi, double(v[n]));
    // Isoparametric is VTK's probe's interpolation. Measured
    // (bench/vtk_resample.py --compare): the masks agree at every node and
    // the values at every node both call valid to 0 at both sizes, so the
    // extremes are VTK's to the float; 1e-4 leaves room for Newton's
    // tolerance should the sampler's change.
    EXPECT_NEAR(lo, vtk.min, 1e-4);
    EXPECT_NEAR(hi, vtk.max, 1e-4);
    // R's trilinear figures, to their two decimals and the interpolations' difference.
    EXPECT_NEAR(lo, vtk.r_min, 0.015);
    EXPECT_NEAR(hi, vtk.r_max, 0.025);
}

TEST(CurvilinearResample, BluntFinInterpolate1) {
    expect_like_vtk({{40, 32, 32}, {0.5686648379774093, 0.2686306512870173, 0.18465308213041676}, 0.39507821202278137,
                     3.2374956607818604, 0.40, 3.26});
}

TEST(CurvilinearResample, BluntFinInterpolate2) {
    expect_like_vtk({{80, 64, 64}, {0.2807332744445438, 0.13218333634757995, 0.09086104041337967}, 0.35809215903282166,
                     4.3076605796813965, 0.36, 4.31});
}

// The resampler's row at a time path (CurvilinearSampler::sample_row: the
// walk's fast path and the chord method) against every node located afresh
// (no hint: the bins, Newton from the centre): the same mask, the same
// values to Newton's tolerance. All of Interpolate-1's nodes, every 5th of
// Interpolate-2's.
TEST(CurvilinearResample, BluntFinRowsGiveEachNodesValueFromAFreshStart) {
    if (!fs::exists(bluntfin() / "bluntfinxyz.bin")) GTEST_SKIP() << "blunt fin data absent (" << bluntfin() << ")";
    const CurvilinearInput input = read_bluntfin();
    const auto blocks = choose_blocks(input.blocks, std::nullopt, std::nullopt);
    const CurvilinearSampler sampler(blocks, "density", Interpolation::isoparametric);
    for (const auto& [dims, every] : {std::pair{GridDims{40, 32, 32}, std::size_t{1}}, std::pair{GridDims{80, 64, 64}, std::size_t{5}}}) {
        const OutputBox box = sampled_bounds_box(sampler.bounds_min(), sampler.bounds_max(), dims, "test");
        const RectilinearGrid grid = resample_grid(
            box, "density", [&](const SampleRow& row, LocatorHint& hint, std::span<float> values, std::span<std::uint8_t> valid) {
                sampler.sample_row(row, hint, values, valid);
            });
        const auto& v = grid.field("density").values;
        std::size_t checked = 0, valid = 0;
        double worst = 0.0;
        for (std::size_t k = 0; k < dims.nz; ++k)
            for (std::size_t j = 0; j < dims.ny; ++j)
                for (std::size_t i = 0; i < dims.nx; ++i) {
                    const std::size_t n = i + dims.nx * (j + dims.ny * k);
                    if (n % every != 0) continue;
                    LocatorHint fresh;
                    const auto cold = sampler.value(box.node(i, j, k), fresh);
                    ++checked;
                    ASSERT_EQ(grid.is_valid(n), cold.has_value()) << dims.nx << ": node " << i << "," << j << "," << k;
                    if (!cold) continue;
                    ++valid;
                    worst = std::max(worst, std::abs(double(v[n]) - *cold) / std::abs(*cold));
                }
        EXPECT_GT(valid, checked * 8 / 10) << dims.nx;
        EXPECT_LT(worst, 1e-6) << dims.nx << ": relative, a float's rounding and Newton's tolerance";
    }
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "scanline/adaptive_refinement.h"

namespace hexray {
namespace {

// Refines one band of an image whose exact pixels `truth` gives, recording
// which pixels were traced.
struct BandRun {
    std::vector<glm::vec4> pixels;
    std::set<std::pair<int, int>> traced;
    std::uint64_t count = 0;
};

template <class Truth>
BandRun refine(float tolerance, int width, int row_begin, int row_end, int height, Truth truth,
               const std::vector<std::uint8_t>& traced_only = {}) {
    BandRun run;
    const AdaptiveRefinement::Trace trace = [&](int x, int y) {
        EXPECT_TRUE(run.traced.insert({x, y}).second) << "traced twice: " << x << ", " << y;
        EXPECT_GE(x, 0);
        EXPECT_LT(x, width);
        EXPECT_GE(y, row_begin);
        EXPECT_LE(y, AdaptiveRefinement::last_row(row_begin, row_end, height));
        return truth(x, y);
    };
    AdaptiveRefinement refinement(tolerance);
    run.count = refinement.refine_band(width, row_begin, row_end, height, trace, traced_only, run.pixels);
    EXPECT_EQ(run.count, run.traced.size());
    return run;
}

glm::vec4 at(const BandRun& run, int width, int row_begin, int x, int y) {
    return run.pixels[static_cast<std::size_t>(y - row_begin) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
}

// Bilinear in the pixel position over each block is what interpolation
// reproduces; a plane is bilinear everywhere.
glm::vec4 plane(int x, int y) {
    const float v = 0.1f + 0.01f * static_cast<float>(x) + 0.02f * static_cast<float>(y);
    return {v, 0.5f * v, 0.25f, 1.0f};
}

TEST(AdaptiveRefinement, ZeroToleranceTracesEveryPixelOfTheBandAndNoOther) {
    const BandRun run = refine(0.0f, 13, 8, 16, 40, plane);
    EXPECT_EQ(run.count, 13u * 8u);
    for (int y = 8; y < 16; ++y)
        for (int x = 0; x < 13; ++x) {
            EXPECT_TRUE(run.traced.count({x, y})) << x << ", " << y;
            EXPECT_EQ(at(run, 13, 8, x, y), plane(x, y));
        }
}

TEST(AdaptiveRefinement, APlaneIsInterpolatedFromTheTestedLattice) {
    static_assert(AdaptiveRefinement::kBlock == 8 && AdaptiveRefinement::kFinestTested == 4);
    const int width = 33, row_begin = 8, row_end = 16;
    const BandRun run = refine(1e-4f, width, row_begin, row_end, 64, plane);
    // 8 × 8 blocks tested at their centres and edge midpoints: the pixels
    // 4 apart, columns 0, 4, ..., 32 on rows 8, 12, 16.
    EXPECT_EQ(run.count, 9u * 3u);
    for (int y : {8, 12, 16})
        for (int x = 0; x <= 32; x += 4) EXPECT_TRUE(run.traced.count({x, y})) << x << ", " << y;
    for (int y = row_begin; y < row_end; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec4 d = glm::abs(at(run, width, row_begin, x, y) - plane(x, y));
            EXPECT_LT(std::max(std::max(d.x, d.y), std::max(d.z, d.w)), 1e-6f) << x << ", " << y;
        }
}

TEST(AdaptiveRefinement, AFilledPixelIsItsBlocksCornerBlendBitForBit) {
    // fill reads a block's corners once; each pixel must still be exactly
    // lerp(lerp(c00, c10, fx), lerp(c01, c11, fx), fy) in float, the
    // blend that is tested, so images do not move with how fill is written.
    const auto bilinear = [](int x, int y) {
        const float fx = static_cast<float>(x), fy = static_cast<float>(y);
        return glm::vec4(0.1f + 0.01f * fx + 0.02f * fy + 0.001f * fx * fy, 0.3f - 0.004f * fx, 0.2f + 0.003f * fy,
                         0.9f);
    };
    const int width = 17, row_begin = 0, row_end = 8;
    const BandRun run = refine(1e-3f, width, row_begin, row_end, 8, bilinear);
    ASSERT_LT(run.count, static_cast<std::uint64_t>(width * 8));  // some pixels were interpolated
    const auto lerp = [](const glm::vec4& a, const glm::vec4& b, float f) { return a + (b - a) * f; };
    int filled = 0;
    for (int bx = 0; bx + 8 < width; bx += 8)
        for (int y = 0; y <= 7; ++y)
            for (int x = bx; x <= bx + 8; ++x) {
                if (run.traced.count({x, y})) continue;
                const glm::vec4 c00 = at(run, width, 0, bx, 0), c10 = at(run, width, 0, bx + 8, 0),
                                c01 = at(run, width, 0, bx, 7), c11 = at(run, width, 0, bx + 8, 7);
                const float fx = static_cast<float>(x - bx) / 8.0f, fy = static_cast<float>(y) / 7.0f;
                EXPECT_EQ(at(run, width, 0, x, y), lerp(lerp(c00, c10, fx), lerp(c01, c11, fx), fy)) << x << ", " << y;
                ++filled;
            }
    EXPECT_GT(filled, 0);
}

TEST(AdaptiveRefinement, AUniformBlockStaysExactlyUniform) {
    const auto grey = [](int, int) { return glm::vec4(0.3f, 0.7f, 0.1f, 0.9f); };
    const BandRun run = refine(0.005f, 17, 0, 8, 8, grey);
    for (const glm::vec4& p : run.pixels) EXPECT_EQ(p, grey(0, 0));
}

TEST(AdaptiveRefinement, AStepEdgeIsTracedDownToSinglePixelsAndComesOutExact) {
    // A vertical edge between columns 5 and 6 and a horizontal one between rows 2 and 3.
    const auto steps = [](int x, int y) {
        return glm::vec4(x <= 5 ? 0.0f : 1.0f, y <= 2 ? 0.0f : 0.5f, 0.0f, 1.0f);
    };
    const int width = 16;
    const BandRun run = refine(0.005f, width, 0, 8, 8, steps);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < width; ++x) EXPECT_EQ(at(run, width, 0, x, y), steps(x, y)) << x << ", " << y;
    EXPECT_TRUE(run.traced.count({5, 1}) && run.traced.count({6, 1})) << "both sides of the edge traced";
    EXPECT_LT(run.count, static_cast<std::uint64_t>(width * 8)) << "blocks away from the edges interpolated";
}

TEST(AdaptiveRefinement, ABlockThatBreaksTheToleranceIsSplit) {
    // A bump at the centre of block [0, 4]²: its corners agree, its centre does not.
    const auto bump = [](int x, int y) { return glm::vec4(x == 2 && y == 2 ? 1.0f : 0.0f, 0, 0, 1); };
    const BandRun run = refine(0.01f, 5, 0, 4, 5, bump);
    for (int y = 0; y <= 3; ++y)
        for (int x = 0; x < 5; ++x) EXPECT_EQ(at(run, 5, 0, x, y), bump(x, y)) << x << ", " << y;
}

TEST(AdaptiveRefinement, MarkedPixelsMakeTheirBlockTracedWhole) {
    const int width = 17;
    std::vector<std::uint8_t> marked(static_cast<std::size_t>(width) * 9, 0);
    marked[1 * width + 5] = 1;  // (5, 1): in the block [0, 8] × [0, 8]
    const BandRun run = refine(0.5f, width, 0, 8, 17, plane, marked);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x <= 8; ++x) EXPECT_TRUE(run.traced.count({x, y})) << x << ", " << y;
    EXPECT_FALSE(run.traced.count({11, 1})) << "the unmarked block beside it is interpolated";
}

TEST(AdaptiveRefinement, OddSizesLastBandsAndSingleRowsOrColumnsAreCovered) {
    struct Case {
        int width, row_begin, row_end, height;
    };
    for (const Case c : {Case{7, 0, 8, 8}, Case{1, 0, 8, 20}, Case{11, 16, 19, 19}, Case{6, 4, 5, 5}, Case{5, 0, 1, 9},
                         Case{2, 0, 2, 2}}) {
        const BandRun run = refine(1e-4f, c.width, c.row_begin, c.row_end, c.height, plane);
        for (int y = c.row_begin; y < c.row_end; ++y)
            for (int x = 0; x < c.width; ++x) {
                const glm::vec4 d = glm::abs(at(run, c.width, c.row_begin, x, y) - plane(x, y));
                EXPECT_LT(std::max(std::max(d.x, d.y), std::max(d.z, d.w)), 1e-6f)
                    << c.width << "×[" << c.row_begin << ", " << c.row_end << ") of " << c.height << ": " << x << ", " << y;
            }
    }
}

TEST(AdaptiveRefinement, BandEdgesAreTracedAtCornersAndMidpointsOfWideBlocks) {
    EXPECT_EQ(AdaptiveRefinement::corner_columns(20), (std::vector<int>{0, 8, 16, 19}));
    EXPECT_EQ(AdaptiveRefinement::band_edge_columns(20), (std::vector<int>{0, 4, 8, 12, 16, 19}));
    EXPECT_EQ(AdaptiveRefinement::band_edge_columns(23), (std::vector<int>{0, 4, 8, 12, 16, 19, 22}));
    EXPECT_EQ(AdaptiveRefinement::band_edge_columns(1), (std::vector<int>{0}));
    // What a band traces on its first row of a plane, where every block is
    // interpolated: exactly those columns.
    const int width = 23;
    const BandRun run = refine(1e-4f, width, 0, 8, 16, plane);
    std::vector<int> first_row;
    for (const auto& [x, y] : run.traced)
        if (y == 0) first_row.push_back(x);
    EXPECT_EQ(first_row, AdaptiveRefinement::band_edge_columns(width));
}

TEST(AdaptiveRefinement, TheLastRowIsTheNextBandsFirstWhereThereIsOne) {
    EXPECT_EQ(AdaptiveRefinement::last_row(0, 8, 20), 8);
    EXPECT_EQ(AdaptiveRefinement::last_row(16, 20, 20), 19);
    EXPECT_EQ(AdaptiveRefinement::last_row(4, 5, 5), 4);
}

}  // namespace
}  // namespace hexray

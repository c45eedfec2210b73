#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/pixel_sampler.h"

namespace hexray {
namespace {

TEST(PixelSampler, OneSampleIsThePixelCentre) {
    const PixelSampler s(1);
    EXPECT_EQ(s.offset(0, 7, 9), glm::dvec2(0.5, 0.5));
}

TEST(PixelSampler, SamplesLieInsideThePixel) {
    for (int n : {2, 3, 4, 5, 9, 16, 17}) {
        const PixelSampler s(n);
        for (int i = 0; i < n; ++i) {
            const glm::dvec2 o = s.offset(i, 3, 4);
            EXPECT_GE(o.x, 0.0);
            EXPECT_LT(o.x, 1.0);
            EXPECT_GE(o.y, 0.0);
            EXPECT_LT(o.y, 1.0);
        }
    }
}

TEST(PixelSampler, SixteenSamplesAreStratifiedInBothAxes) {
    // Correlated multi-jitter: each of the n columns (and rows) of width 1/n
    // holds exactly one sample.
    const int n = 16;
    const PixelSampler s(n);
    std::set<int> columns, rows;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 o = s.offset(i, 11, 5);
        columns.insert(static_cast<int>(o.x * n));
        rows.insert(static_cast<int>(o.y * n));
    }
    EXPECT_EQ(columns.size(), 16u);
    EXPECT_EQ(rows.size(), 16u);
}

TEST(PixelSampler, FourSamplesFillTheFourQuadrants) {
    const PixelSampler s(4);
    std::set<std::pair<int, int>> quadrants;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 o = s.offset(i, 2, 2);
        quadrants.insert({static_cast<int>(o.x * 2), static_cast<int>(o.y * 2)});
    }
    EXPECT_EQ(quadrants.size(), 4u);
}

TEST(PixelSampler, DeterministicAndDifferentBetweenPixels) {
    const PixelSampler a(8), b(8);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(a.offset(i, 5, 6), b.offset(i, 5, 6));
    bool differs = false;
    for (int i = 0; i < 8; ++i) differs = differs || a.offset(i, 5, 6) != a.offset(i, 6, 5);
    EXPECT_TRUE(differs);
}

TEST(PixelSampler, RejectsZeroSamples) { EXPECT_THROW(PixelSampler(0), std::invalid_argument); }

}  // namespace
}  // namespace hexray

// SegmentCubic: a trilinear polynomial along a line is the cubic
// cubic_along gives, for both interpolants the renderer pre-integrates.

#include <gtest/gtest.h>

#include <random>

#include "grid/interpolation.h"
#include "grid/segment_cubic.h"

namespace hexray {
namespace {

CornerValues random_values(std::mt19937& rng) {
    std::uniform_real_distribution<double> value(-2.0, 3.0);
    CornerValues v;
    for (double& x : v) x = value(rng);
    return v;
}

TEST(SegmentCubic, TheIsoparametricInterpolantAlongAChordIsTheCubic) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> local(-0.2, 1.2);
    for (int trial = 0; trial < 50; ++trial) {
        const CornerValues values = random_values(rng);
        const glm::dvec3 l0(local(rng), local(rng), local(rng)), l1(local(rng), local(rng), local(rng));
        const SegmentCubic cubic = cubic_along(corner_monomials(values), l0, l1 - l0);
        for (double x : {0.0, 0.1, 1.0 / 3.0, 0.5, 0.77, 1.0}) {
            const double want = weighted_sum(trilinear_weights(l0 + x * (l1 - l0)), values);
            EXPECT_NEAR(cubic(x), want, 1e-12) << trial << " " << x;
        }
        EXPECT_NEAR(cubic.front(), weighted_sum(trilinear_weights(l0), values), 1e-12);
        EXPECT_NEAR(cubic.back(), weighted_sum(trilinear_weights(l1), values), 1e-12);
    }
}

TEST(SegmentCubic, RsPhysicalTrilinearAlongASegmentIsTheCubic) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2), point(-0.5, 1.5);
    int fitted = 0;
    for (int trial = 0; trial < 50; ++trial) {
        CellCorners corners;
        for (int c = 0; c < 8; ++c)
            corners[static_cast<std::size_t>(c)] =
                glm::dvec3(3.0 + (c & 1), -1.0 + ((c >> 1) & 1), 2.0 + ((c >> 2) & 1)) +
                glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
        const auto fit = PhysicalTrilinear::fit(corners, random_values(rng));
        if (!fit) continue;
        ++fitted;
        const glm::dvec3 p0 = glm::dvec3(3.0, -1.0, 2.0) + glm::dvec3(point(rng), point(rng), point(rng));
        const glm::dvec3 p1 = glm::dvec3(3.0, -1.0, 2.0) + glm::dvec3(point(rng), point(rng), point(rng));
        const SegmentCubic cubic = cubic_along(*fit, p0, p1);
        for (double x : {0.0, 0.25, 0.5, 0.6, 1.0})
            EXPECT_NEAR(cubic(x), (*fit)(p0 + x * (p1 - p0)), 1e-12) << trial << " " << x;
    }
    EXPECT_GT(fitted, 40);
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "grid/interpolation.h"

namespace hexray {
namespace {

// Sums and products of 8 terms of order 1: a few ulps each.
constexpr double kRounding = 1e-14;

std::array<glm::dvec3, 8> box_corners(glm::dvec3 lo, glm::dvec3 hi) {
    std::array<glm::dvec3, 8> c{};
    for (int i = 0; i < 8; ++i)
        c[static_cast<std::size_t>(i)] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y,
                                          (i & 4) ? hi.z : lo.z};
    return c;
}

// A hexahedron that is no box (R's curvilinear cells): corners jittered.
std::array<glm::dvec3, 8> skewed_corners() {
    auto c = box_corners({0.0, 0.0, 0.0}, {1.0, 2.0, 1.5});
    c[1] += glm::dvec3(0.2, -0.1, 0.05);
    c[2] += glm::dvec3(-0.15, 0.1, 0.0);
    c[6] += glm::dvec3(0.1, 0.3, -0.2);
    c[7] += glm::dvec3(-0.05, 0.0, 0.25);
    return c;
}

double sum(const CornerWeights& w) { return std::accumulate(w.begin(), w.end(), 0.0); }

TEST(Interpolation, TrilinearWeightsSumToOne) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 200; ++n) {
        const CornerWeights w = trilinear_weights({u(rng), u(rng), u(rng)});
        EXPECT_NEAR(sum(w), 1.0, kRounding);
        for (double x : w) EXPECT_GE(x, 0.0);
    }
}

TEST(Interpolation, TrilinearWeightsAtCornersAreExactlyOneAndZero) {
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 f((c & 1) ? 1.0 : 0.0, (c & 2) ? 1.0 : 0.0, (c & 4) ? 1.0 : 0.0);
        const CornerWeights w = trilinear_weights(f);
        for (int i = 0; i < 8; ++i)
            EXPECT_EQ(w[static_cast<std::size_t>(i)], i == c ? 1.0 : 0.0) << c << " " << i;
    }
    // Corner numbering: corner = di + 2·dj + 4·dk.
    const CornerWeights w = trilinear_weights({1.0, 0.0, 1.0});
    EXPECT_EQ(w[5], 1.0);
}

TEST(Interpolation, TrilinearReproducesALinearFieldExactly) {
    // v = a + b·x + c·y + d·z on the unit cell: trilinear reproduces it, and
    // also the bilinear and trilinear product terms it is built from.
    auto field = [](const glm::dvec3& p) { return 1.5 - 2.0 * p.x + 0.75 * p.y + 3.0 * p.z; };
    auto product = [](const glm::dvec3& p) { return 2.0 * p.x * p.y * p.z - p.x * p.z + 0.5 * p.y; };
    std::array<double, 8> v{}, q{};
    const auto corners = box_corners(glm::dvec3(0.0), glm::dvec3(1.0));
    for (std::size_t i = 0; i < 8; ++i) {
        v[i] = field(corners[i]);
        q[i] = product(corners[i]);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 f(u(rng), u(rng), u(rng));
        const CornerWeights w = trilinear_weights(f);
        EXPECT_NEAR(weighted_sum(w, v), field(f), kRounding);
        EXPECT_NEAR(weighted_sum(w, q), product(f), kRounding);
    }
    EXPECT_NEAR(weighted_sum(trilinear_weights({0.5, 0.5, 0.5}), v), field({0.5, 0.5, 0.5}), kRounding);
}

TEST(Interpolation, InverseDistanceIsExactlyTheCornerValueAtACorner) {
    const std::array<double, 8> values = {3.0, -1.0, 7.5, 0.25, 2.0, 9.0, -4.0, 1.0};
    for (const auto& corners : {box_corners({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}),
                                box_corners({-3.0, 10.0, 0.5}, {-2.9, 12.0, 0.75}), skewed_corners()}) {
        for (std::size_t c = 0; c < 8; ++c) {
            const CornerWeights w = inverse_distance_weights(corners, corners[c]);
            for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(w[i], i == c ? 1.0 : 0.0) << c << " " << i;
            EXPECT_EQ(weighted_sum(w, values), values[c]);
        }
    }
}

TEST(Interpolation, InverseDistanceWeightsSumToOneAndAreInverseSquareDistances) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    for (const auto& corners : {box_corners({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}), skewed_corners()}) {
        for (int n = 0; n < 100; ++n) {
            const glm::dvec3 p(u(rng), u(rng) * 2.0, u(rng) * 1.5);
            const CornerWeights w = inverse_distance_weights(corners, p);
            EXPECT_NEAR(sum(w), 1.0, kRounding);
            // R's product form equals 1/dᵢ² normalised away from the corners.
            std::array<double, 8> inverse{};
            double total = 0.0;
            for (std::size_t i = 0; i < 8; ++i) {
                const glm::dvec3 d = corners[i] - p;
                inverse[i] = 1.0 / glm::dot(d, d);
                total += inverse[i];
            }
            for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(w[i], inverse[i] / total, kRounding) << i;
        }
    }
}

TEST(Interpolation, InverseDistanceNearACornerTendsToItsValue) {
    // Continuous into the corner: 1e-6 away, the other corners' weights are
    // of order (1e-6)² relative.
    const auto corners = box_corners(glm::dvec3(0.0), glm::dvec3(1.0));
    const CornerWeights w = inverse_distance_weights(corners, corners[6] + glm::dvec3(1e-6, -1e-6, 0.0));
    EXPECT_NEAR(w[6], 1.0, 1e-10);
    EXPECT_NEAR(sum(w), 1.0, kRounding);
}

TEST(Interpolation, InverseDistanceWeightsAreEqualAtACubesCentre) {
    for (const auto& corners :
         {box_corners(glm::dvec3(0.0), glm::dvec3(1.0)), box_corners({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}),
          box_corners({2.0, 3.0, 4.0}, {2.5, 3.5, 4.5})}) {
        const glm::dvec3 centre = 0.5 * (corners[0] + corners[7]);
        const CornerWeights w = inverse_distance_weights(corners, centre);
        // Every distance is the same number, so every weight is the same
        // number; 1/8 to rounding in the normalisation.
        for (double x : w) {
            EXPECT_EQ(x, w[0]);
            EXPECT_DOUBLE_EQ(x, 0.125);
        }
    }
}

TEST(Interpolation, InverseDistanceOnACollapsedCellSharesAmongCoincidentCorners) {
    // A cell flattened in z (a single-plane axis): corners come in coincident pairs.
    auto corners = box_corners(glm::dvec3(0.0), {1.0, 1.0, 0.0});
    const CornerWeights w = inverse_distance_weights(corners, corners[3]);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(w[i], (i == 3 || i == 7) ? 0.5 : 0.0) << i;
}

TEST(Interpolation, ParseAndToStringRoundTrip) {
    for (Interpolation m : {Interpolation::nearest, Interpolation::trilinear, Interpolation::inverse_distance,
                            Interpolation::isoparametric}) {
        const auto parsed = parse_interpolation(to_string(m));
        ASSERT_TRUE(parsed.has_value()) << to_string(m);
        EXPECT_EQ(*parsed, m);
    }
    EXPECT_EQ(to_string(Interpolation::inverse_distance), "inverse_distance");
    EXPECT_EQ(parse_interpolation("trilinear"), Interpolation::trilinear);
    EXPECT_FALSE(parse_interpolation("Trilinear").has_value());
    EXPECT_FALSE(parse_interpolation("idw").has_value());
    EXPECT_FALSE(parse_interpolation("").has_value());
    EXPECT_FALSE(parse_interpolation("nearest ").has_value());
}

}  // namespace
}  // namespace hexray

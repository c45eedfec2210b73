#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "composite/isosurface.h"

namespace hexray {
namespace {

int crossings(const std::vector<double>& samples, double level) {
    int n = 0;
    for (std::size_t i = 1; i < samples.size(); ++i) n += crosses_level(samples[i - 1], samples[i], level);
    return n;
}

TEST(Isosurface, CrossesLevelWhenExactlyOneSampleIsBelow) {
    EXPECT_TRUE(crosses_level(0.0, 2.0, 1.0));
    EXPECT_TRUE(crosses_level(2.0, 0.0, 1.0));
    EXPECT_FALSE(crosses_level(0.0, 0.5, 1.0));
    EXPECT_FALSE(crosses_level(1.5, 2.0, 1.0));
    // Half-open: a sample at the level is on the upper side.
    EXPECT_TRUE(crosses_level(0.0, 1.0, 1.0));
    EXPECT_FALSE(crosses_level(1.0, 2.0, 1.0));
    EXPECT_FALSE(crosses_level(1.0, 1.0, 1.0));
    EXPECT_TRUE(crosses_level(1.0, 0.0, 1.0));
    EXPECT_FALSE(crosses_level(2.0, 1.0, 1.0));
}

TEST(Isosurface, SampleExactlyAtTheLevelCountsOnce) {
    // Rising and falling through the level with a sample landing on it: one
    // crossing, not zero and not two, wherever in the sequence it lies.
    EXPECT_EQ(crossings({0.0, 1.0, 2.0}, 1.0), 1);
    EXPECT_EQ(crossings({2.0, 1.0, 0.0}, 1.0), 1);
    EXPECT_EQ(crossings({-3.0, -1.0, 0.0, 1.0, 2.0, 5.0}, 1.0), 1);
    EXPECT_EQ(crossings({0.0, 1.0, 1.0, 1.0, 2.0}, 1.0), 1);  // resting on it
    EXPECT_EQ(crossings({0.0, 0.5, 2.0}, 1.0), 1);            // between samples
    // In and out again: two.
    EXPECT_EQ(crossings({0.0, 2.0, 1.0, 0.0}, 1.0), 2);
    EXPECT_EQ(crossings({0.0, 1.0, 2.0, 1.0, 0.0}, 1.0), 2);
}

TEST(Isosurface, TouchingFromBelowCountsTwiceTouchingFromAboveNever) {
    // Reaching the level from below is entering the upper side, and dropping
    // back is leaving it: enter and leave.
    EXPECT_EQ(crossings({0.0, 1.0, 0.0}, 1.0), 2);
    EXPECT_EQ(crossings({0.0, 1.0, 1.0, 0.0}, 1.0), 2);
    // From above it never leaves the upper side.
    EXPECT_EQ(crossings({2.0, 1.0, 2.0}, 1.0), 0);
    EXPECT_EQ(crossings({1.0, 1.0, 1.0}, 1.0), 0);
}

TEST(Isosurface, CrossingsOfASampledSineMatchItsZeros) {
    // 0.5 + sin over [0, 10π): level 0.5 is crossed at the 9 interior zeros
    // π … 9π, and not at 0 (sin(0) = 0 exactly puts the first sample on the
    // upper side, and the curve rises from there). With n = 50, 100, 1000 a
    // sample lands on every zero (rounded to either side of the level); with
    // n = 97 none does. The count is the same either way.
    for (int n : {50, 97, 100, 1000}) {
        std::vector<double> samples;
        for (int s = 0; s < n; ++s) samples.push_back(0.5 + std::sin(10.0 * std::numbers::pi * s / n));
        EXPECT_EQ(crossings(samples, 0.5), 9) << n;
    }
    // A level no sample lands on, samples dense enough to resolve every
    // crossing (spacing at most 10π/50 < 2.5, the shortest gap between two
    // crossings of 0.3): exactly twice per period.
    for (int n : {50, 97, 1000}) {
        std::vector<double> samples;
        for (int s = 0; s <= n; ++s) samples.push_back(std::sin(10.0 * std::numbers::pi * (s + 0.25) / n));
        EXPECT_EQ(crossings(samples, 0.3), 10) << n;
    }
}

TEST(Isosurface, RefineCrossingOfALinearFunctionIsExact) {
    // The false-position step is exact for a linear function: what is left is
    // rounding in one interpolation on values of order 1, a few 1e-16.
    constexpr double kExact = 1e-15;
    auto f = [](double t) { return 3.0 * t - 1.0; };
    const double root = (0.5 + 1.0) / 3.0;  // f = 0.5
    EXPECT_NEAR(refine_crossing(f, 0.0, f(0.0), 1.0, f(1.0), 0.5, 1e-9), root, kExact);
    // Falling through the level: the bracket the other way round.
    auto g = [](double t) { return 4.0 - 2.0 * t; };
    EXPECT_NEAR(refine_crossing(g, 1.0, g(1.0), 3.0, g(3.0), 1.25, 1e-9), 1.375, kExact);
    // A loose tolerance changes nothing for a linear function.
    EXPECT_NEAR(refine_crossing(f, 0.0, f(0.0), 1.0, f(1.0), 0.5, 10.0), root, kExact);
    // At an end of the bracket.
    EXPECT_NEAR(refine_crossing(f, 0.0, f(0.0), 1.0, f(1.0), 2.0, 1e-9), 1.0, kExact);
}

TEST(Isosurface, RefineCrossingOfACubicToTheTolerance) {
    auto f = [](double t) { return t * t * t - 2.0 * t; };  // f = 0 at √2 in [1, 2]
    const double root = std::sqrt(2.0);
    for (double tolerance : {1e-3, 1e-6, 1e-10}) {
        EXPECT_NEAR(refine_crossing(f, 1.0, f(1.0), 2.0, f(2.0), 0.0, tolerance), root, tolerance)
            << tolerance;
        // The same crossing with the function falling.
        auto g = [&](double t) { return -f(t); };
        EXPECT_NEAR(refine_crossing(g, 1.0, g(1.0), 2.0, g(2.0), 0.0, tolerance), root, tolerance)
            << tolerance;
    }
    // A level other than 0: t³ − 2t = 4 at t = 2.
    EXPECT_NEAR(refine_crossing(f, 1.5, f(1.5), 3.0, f(3.0), 4.0, 1e-8), 2.0, 1e-8);
}

TEST(Isosurface, RefineCrossingOfASineToTheTolerance) {
    auto f = [](double t) { return std::sin(t); };
    const double pi = std::numbers::pi;
    for (double tolerance : {1e-4, 1e-8, 1e-12}) {
        // Falling through 0 at π, rising at 2π, and through 0.5 at π/6.
        EXPECT_NEAR(refine_crossing(f, 2.0, f(2.0), 4.0, f(4.0), 0.0, tolerance), pi, tolerance);
        EXPECT_NEAR(refine_crossing(f, 5.0, f(5.0), 7.0, f(7.0), 0.0, tolerance), 2.0 * pi, tolerance);
        EXPECT_NEAR(refine_crossing(f, 0.0, f(0.0), 1.5, f(1.5), 0.5, tolerance), pi / 6.0, tolerance);
        EXPECT_NEAR(refine_crossing(f, 2.0, f(2.0), 3.0, f(3.0), 0.5, tolerance), 5.0 * pi / 6.0, tolerance);
    }
}

TEST(Isosurface, RefineCrossingStaysInsideTheBracketAndIsCheap) {
    // A steep step: false position alone would crawl; the alternating
    // bisection halves the bracket every two evaluations.
    int evaluations = 0;
    auto f = [&](double t) {
        ++evaluations;
        return std::tanh(1e4 * (t - 0.3));
    };
    const double t = refine_crossing(f, 0.0, f(0.0), 1.0, f(1.0), 0.0, 1e-9);
    EXPECT_NEAR(t, 0.3, 1e-9);
    // 2 for the ends, then at most 2 per halving of a unit bracket to 1e-9.
    EXPECT_LE(evaluations, 2 + 2 * 30 + 2);
    for (double level : {-0.999, -0.5, 0.0, 0.7, 0.999}) {
        const double r = refine_crossing(f, 0.0, f(0.0), 1.0, f(1.0), level, 1e-9);
        EXPECT_GE(r, 0.0);
        EXPECT_LE(r, 1.0);
        EXPECT_NEAR(r, 0.3 + std::atanh(level) / 1e4, 1e-9) << level;
    }
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include "composite/pixel.h"

namespace hexray {
namespace {

struct Layer {
    glm::dvec3 color;
    double alpha;
};

// "over" of two layers, front layer f over back layer b, premultiplied.
Layer over(const Layer& f, const Layer& b) {
    return {f.color + (1.0 - f.alpha) * b.color, f.alpha + (1.0 - f.alpha) * b.alpha};
}

TEST(Pixel, StartsEmptyAndTransparent) {
    const Pixel p;
    EXPECT_EQ(p.alpha(), 0.0);
    EXPECT_EQ(p.color(), glm::dvec3(0.0));
    EXPECT_FALSE(p.is_opaque());
}

TEST(Pixel, CompositeFrontToBackMatchesOverFormula) {
    Pixel p;
    p.composite({1.0, 0.0, 0.0}, 0.25);
    p.composite({0.0, 1.0, 0.0}, 0.5);
    // Red premultiplied 0.25, then green behind: 0.75 · 0.5 of it.
    EXPECT_DOUBLE_EQ(p.color().x, 0.25);
    EXPECT_DOUBLE_EQ(p.color().y, 0.375);
    EXPECT_DOUBLE_EQ(p.color().z, 0.0);
    EXPECT_DOUBLE_EQ(p.alpha(), 0.625);
}

TEST(Pixel, OverIsAssociative) {
    const Layer a{{0.1, 0.2, 0.05}, 0.3}, b{{0.4, 0.1, 0.2}, 0.6}, c{{0.2, 0.2, 0.7}, 0.9};
    const Layer left = over(over(a, b), c);
    const Layer right = over(a, over(b, c));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(left.color[i], right.color[i], 1e-15);
    EXPECT_NEAR(left.alpha, right.alpha, 1e-15);

    // The pixel composites one layer at a time, front to back: the same result.
    Pixel p(1.0);
    for (const Layer& l : {a, b, c}) p.composite_premultiplied(l.color, l.alpha);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.color()[i], left.color[i], 1e-15);
    EXPECT_NEAR(p.alpha(), left.alpha, 1e-15);
}

TEST(Pixel, OpaqueAtDefaultThreshold) {
    Pixel p;
    EXPECT_DOUBLE_EQ(p.threshold(), 0.99);
    p.composite({1, 1, 1}, 0.9);
    EXPECT_FALSE(p.is_opaque());  // 0.9
    p.composite({1, 1, 1}, 0.89);
    EXPECT_FALSE(p.is_opaque());  // 0.989
    p.composite({1, 1, 1}, 0.2);
    EXPECT_TRUE(p.is_opaque());   // 0.9912
}

TEST(Pixel, ThresholdIsSettable) {
    Pixel p(0.5);
    p.composite({1, 1, 1}, 0.49);
    EXPECT_FALSE(p.is_opaque());
    p.composite({1, 1, 1}, 0.02);
    EXPECT_TRUE(p.is_opaque());
}

TEST(Pixel, FullOpacityHidesEverythingBehind) {
    Pixel p;
    p.composite({0.2, 0.4, 0.6}, 1.0);
    p.composite({1.0, 1.0, 1.0}, 1.0);
    EXPECT_EQ(p.color(), glm::dvec3(0.2, 0.4, 0.6));
    EXPECT_EQ(p.alpha(), 1.0);
}

}  // namespace
}  // namespace hexray

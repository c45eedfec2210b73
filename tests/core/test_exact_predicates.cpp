// Exact predicates: the decisions grid/hex_containment.h builds on.

#include <gtest/gtest.h>

#include "core/exact_predicates.h"

namespace hexray {
namespace {

TEST(ExactPredicates, OrientationSignIsExactForCoplanarAndNearlyCoplanarPoints) {
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_EQ(orientation_sign(a, b, c, {0.3, 0.3, 1.0}), -orientation_sign(a, b, c, {0.3, 0.3, -1.0}));
    EXPECT_NE(orientation_sign(a, b, c, {0.3, 0.3, 1.0}), 0);
    EXPECT_EQ(orientation_sign(a, b, c, {0.3, 0.7, 0.0}), 0);
    EXPECT_NE(orientation_sign(a, b, c, {0.3, 0.7, 1e-300}), 0) << "a floating-point determinant would round to 0";
    // On the plane z = x + y, with coordinates doubles represent exactly.
    EXPECT_EQ(orientation_sign({0, 0, 0}, {1, 0, 1}, {0, 1, 1}, {0.5, 0.25, 0.75}), 0);
}

TEST(ExactPredicates, TriangleContainsItsClosureOnly) {
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_TRUE(triangle_contains(a, b, c, {0.25, 0.25, 0.0}));
    EXPECT_TRUE(triangle_contains(a, b, c, {0.5, 0.5, 0.0})) << "on the edge bc";
    EXPECT_TRUE(triangle_contains(a, b, c, b)) << "a vertex";
    EXPECT_FALSE(triangle_contains(a, b, c, {0.5, 0.500001, 0.0}));
    EXPECT_FALSE(triangle_contains(a, b, c, {0.25, 0.25, 1e-300})) << "off the plane";
}

}  // namespace
}  // namespace hexray

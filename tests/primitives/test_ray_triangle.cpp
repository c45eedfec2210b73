#include <gtest/gtest.h>

#include <cmath>

#include "primitives/ray_triangle.h"

namespace hexray {
namespace {

Ray ray(glm::dvec3 origin, glm::dvec3 direction) {
    Ray r;
    r.origin = origin;
    r.direction = direction;
    return r;
}

const glm::dvec3 A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0};

TEST(RayTriangle, HitGivesDepthAndBarycentrics) {
    const auto hit = intersect_triangle(RayTriangleFrame(ray({0.25, 0.5, 2.0}, {0, 0, -1})), A, B, C);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 2.0);
    EXPECT_DOUBLE_EQ(hit->b0, 0.25);
    EXPECT_DOUBLE_EQ(hit->b1, 0.25);
    EXPECT_DOUBLE_EQ(hit->b2, 0.5);
}

TEST(RayTriangle, DepthIsInUnitsOfTheRayParameter) {
    // A direction of length 2 halves t.
    const auto hit = intersect_triangle(RayTriangleFrame(ray({0.2, 0.2, 3.0}, {0, 0, -2})), A, B, C);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 1.5);
}

TEST(RayTriangle, BothWindingsAreHit) {
    const RayTriangleFrame f(ray({0.2, 0.2, 1.0}, {0, 0, -1}));
    EXPECT_TRUE(intersect_triangle(f, A, B, C));
    EXPECT_TRUE(intersect_triangle(f, A, C, B));
}

TEST(RayTriangle, MissesOutside) {
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({0.6, 0.6, 1.0}, {0, 0, -1})), A, B, C));
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({-0.01, 0.5, 1.0}, {0, 0, -1})), A, B, C));
}

TEST(RayTriangle, RespectsTheDepthRange) {
    Ray r = ray({0.2, 0.2, 1.0}, {0, 0, -1});
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({0.2, 0.2, -1.0}, {0, 0, -1})), A, B, C));  // behind
    r.t_max = 0.5;
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(r), A, B, C));
    r.t_max = 2.0;
    r.t_min = 1.0;  // the hit at t = 1 is not strictly inside (t_min, t_max)
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(r), A, B, C));
}

TEST(RayTriangle, WorksForEveryDominantAxisAndSign) {
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            // The triangle in the plane perpendicular to `axis`, at coordinate 0.
            auto lift = [&](double u, double v) {
                glm::dvec3 p(0.0);
                p[(axis + 1) % 3] = u;
                p[(axis + 2) % 3] = v;
                return p;
            };
            glm::dvec3 origin = lift(0.2, 0.3), dir(0.0);
            origin[axis] = -3.0 * sign;
            dir[axis] = sign;
            dir[(axis + 1) % 3] = 0.01;
            const auto hit = intersect_triangle(RayTriangleFrame(ray(origin, dir)), lift(0, 0), lift(1, 0), lift(0, 1));
            ASSERT_TRUE(hit) << "axis " << axis << " sign " << sign;
            EXPECT_NEAR(hit->t, 3.0, 1e-12);
            EXPECT_NEAR(hit->b1, 0.23, 1e-12);
            EXPECT_NEAR(hit->b2, 0.3, 1e-12);
        }
}

TEST(RayTriangle, GrazingRayInThePlaneNeverHits) {
    // Along the plane, through the interior, along an edge, and through a vertex.
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({-1, 0.25, 0}, {1, 0, 0})), A, B, C));
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({-1, 0, 0}, {1, 0, 0})), A, B, C));
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({-1, -1, 0}, {1, 1, 0})), A, B, C));
    // Parallel to the plane above it.
    EXPECT_FALSE(intersect_triangle(RayTriangleFrame(ray({-1, 0.25, 0.1}, {1, 0, 0})), A, B, C));
}

TEST(RayTriangle, DegenerateTrianglesAreNeverHit) {
    const RayTriangleFrame f(ray({0.0, 0.0, 1.0}, {0, 0, -1}));
    EXPECT_FALSE(intersect_triangle(f, A, A, A));
    EXPECT_FALSE(intersect_triangle(f, A, B, B));
    const RayTriangleFrame g(ray({0.5, 0.0, 1.0}, {0, 0, -1}));
    EXPECT_FALSE(intersect_triangle(g, A, B, {2, 0, 0}));  // collinear
}

TEST(RayTriangle, SharedEdgeOfTwoTrianglesCountsOnce) {
    // The square (0,0)-(1,1) split along its diagonal; the ray hits the diagonal.
    const glm::dvec3 D{1, 1, 0};
    const RayTriangleFrame f(ray({0.5, 0.5, 1.0}, {0, 0, -1}));
    const bool first = intersect_triangle(f, A, B, D).has_value();
    const bool second = intersect_triangle(f, A, D, C).has_value();
    EXPECT_NE(first, second);
}

TEST(RayTriangle, SharedEdgeCountsOnceWhateverTheWindings) {
    const glm::dvec3 D{1, 1, 0};
    const RayTriangleFrame f(ray({0.25, 0.25, 1.0}, {0, 0, -1}));
    for (bool flip_first : {false, true})
        for (bool flip_second : {false, true}) {
            const bool first = flip_first ? intersect_triangle(f, A, D, B).has_value()
                                          : intersect_triangle(f, A, B, D).has_value();
            const bool second = flip_second ? intersect_triangle(f, A, C, D).has_value()
                                            : intersect_triangle(f, A, D, C).has_value();
            EXPECT_NE(first, second) << flip_first << flip_second;
        }
}

}  // namespace
TEST(RayTriangle, AnEdgeFunctionReversedIsExactlyNegated) {
    // Shapes evaluate a shared edge once, in one direction: that relies on
    // the reverse edge giving exactly the negated value and sign, ties too.
    const ProjectedVertex cases[][2] = {
        {{0.3, -0.7, 1.0}, {-1.1, 0.9, 2.0}},  // an ordinary edge
        {{1.0, 2.0, 0.0}, {-2.0, -4.0, 0.0}},  // through the origin: value exactly 0
        {{0.0, 0.0, 0.0}, {0.0, 3.0, 0.0}},    // through the origin, vertical
        {{2.0, 0.0, 0.0}, {-5.0, 0.0, 0.0}},   // through the origin, horizontal: the ε² term decides
    };
    for (const auto& [p, q] : cases) {
        const EdgeFunction forward = edge_function(p, q), backward = edge_function(q, p);
        EXPECT_EQ(forward.value, -backward.value);
        EXPECT_EQ(forward.sign, -backward.sign);
        EXPECT_NE(forward.sign, 0);
    }
    const ProjectedVertex point{1.0, 1.0, 0.0};
    EXPECT_EQ(edge_function(point, point).sign, 0);  // a point in projection: no side
    const ProjectedVertex nan{std::nan(""), 0.0, 0.0};
    EXPECT_EQ(edge_function(nan, point).sign, 0);  // never a hit
}

}  // namespace hexray

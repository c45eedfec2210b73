#include <gtest/gtest.h>

#include <stdexcept>

#include "core/transform.h"

namespace hexray {
namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Transform, TranslateMovesPointsNotVectors) {
    const Transform t = Transform::translate({1, 2, 3});
    expect_near(t.point({1, 1, 1}), {2, 3, 4});
    expect_near(t.vector({1, 1, 1}), {1, 1, 1});
}

TEST(Transform, RotateIsCounterClockwiseAboutTheAxisInDegrees) {
    const Transform t = Transform::rotate({0, 0, 1}, 90.0);
    expect_near(t.point({1, 0, 0}), {0, 1, 0});
    const Transform y = Transform::rotate({0, 2, 0}, 90.0);  // axis need not be unit
    expect_near(y.point({0, 0, 1}), {1, 0, 0});
}

TEST(Transform, StepsApplyInTheOrderGiven) {
    const Transform scale_then_move = Transform::scale({2, 2, 2}).then(Transform::translate({1, 0, 0}));
    expect_near(scale_then_move.point({1, 1, 1}), {3, 2, 2});
    const Transform move_then_scale = Transform::translate({1, 0, 0}).then(Transform::scale({2, 2, 2}));
    expect_near(move_then_scale.point({1, 1, 1}), {4, 2, 2});
}

TEST(Transform, InverseUndoesTheTransform) {
    const Transform t = Transform::scale({1, 3, 0.5})
                            .then(Transform::rotate({1, 1, 0}, 33.0))
                            .then(Transform::translate({-2, 5, 1}));
    const glm::dvec3 p{0.3, -1.7, 2.2};
    expect_near(t.inverse_point(t.point(p)), p);
    expect_near(t.inverse_vector(t.vector(p)), p);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
    const Transform t = Transform::scale({4, 1, 1});
    const glm::dvec3 tangent = t.vector(glm::dvec3(1, 1, 0));
    const glm::dvec3 normal = t.normal(glm::dvec3(1, -1, 0));
    EXPECT_NEAR(glm::dot(tangent, normal), 0.0, 1e-12);
}

TEST(Transform, MirroringFlipsOrientation) {
    EXPECT_TRUE(Transform::scale({-1, 1, 1}).flips_orientation());
    EXPECT_FALSE(Transform::rotate({0, 1, 0}, 123.0).flips_orientation());
}

TEST(Transform, RejectsSingularSteps) {
    EXPECT_THROW(Transform::scale({1, 0, 1}), std::invalid_argument);
    EXPECT_THROW(Transform::rotate({0, 0, 0}, 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace hexray

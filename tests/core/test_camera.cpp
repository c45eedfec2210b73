#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/camera.h"

namespace hexray {
namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

CameraSettings looking_down_minus_z(Projection projection) {
    CameraSettings s;
    s.projection = projection;
    s.eye = {0.0, 0.0, 10.0};
    s.look_at = {0.0, 0.0, 0.0};
    s.up = {0.0, 1.0, 0.0};
    s.fov_degrees = 90.0;
    s.view_height = 4.0;
    return s;
}

TEST(Camera, BasisIsRightHandedWithRightEqualForwardCrossUp) {
    const Camera cam(looking_down_minus_z(Projection::perspective), 64, 32);
    expect_near(cam.forward(), {0, 0, -1});
    expect_near(cam.right(), {1, 0, 0});  // (-z) × y = +x
    expect_near(cam.up(), {0, 1, 0});
}

TEST(Camera, UpIsMadeOrthogonalToTheView) {
    CameraSettings s = looking_down_minus_z(Projection::perspective);
    s.up = {0.0, 1.0, -0.7};  // tilted towards the view direction
    const Camera cam(s, 10, 10);
    EXPECT_NEAR(glm::dot(cam.up(), cam.forward()), 0.0, 1e-15);
    expect_near(cam.up(), {0, 1, 0});
}

TEST(Camera, PerspectiveCentreRayIsTheViewDirection) {
    const Camera cam(looking_down_minus_z(Projection::perspective), 64, 32);
    const Ray r = cam.ray_through(32.0, 16.0);
    expect_near(r.origin, {0, 0, 10});
    expect_near(r.direction, {0, 0, -1});
}

TEST(Camera, PerspectivePixelCornersFollowTheVerticalFov) {
    // fov 90: the top edge of the image is at 45 degrees; aspect 2 widens x.
    const Camera cam(looking_down_minus_z(Projection::perspective), 64, 32);
    const Ray top_left = cam.ray_through(0.0, 0.0);
    expect_near(top_left.direction, glm::normalize(glm::dvec3(-2.0, 1.0, -1.0)));
    const Ray bottom_right = cam.ray_through(64.0, 32.0);
    expect_near(bottom_right.direction, glm::normalize(glm::dvec3(2.0, -1.0, -1.0)));
}

TEST(Camera, PerspectivePixelCentreRayOfFirstPixel) {
    const Camera cam(looking_down_minus_z(Projection::perspective), 4, 4);
    // Pixel (0, 0)'s centre is (0.5, 0.5): screen coordinates (-0.75, +0.75).
    const Ray r = cam.ray_through(0.5, 0.5);
    expect_near(r.direction, glm::normalize(glm::dvec3(-0.75, 0.75, -1.0)));
}

TEST(Camera, RowZeroIsTheTopOfTheImage) {
    const Camera cam(looking_down_minus_z(Projection::perspective), 100, 100);
    const auto above = cam.project({0.0, 1.0, 0.0});
    const auto below = cam.project({0.0, -1.0, 0.0});
    ASSERT_TRUE(above && below);
    EXPECT_LT(above->y, 50.0);
    EXPECT_GT(below->y, 50.0);
}

TEST(Camera, ProjectInvertsRayThrough) {
    for (Projection p : {Projection::perspective, Projection::orthographic}) {
        CameraSettings s = looking_down_minus_z(p);
        s.eye = {3.0, -2.0, 7.0};
        s.look_at = {0.5, 1.0, -1.0};
        s.up = {0.2, 1.0, 0.1};
        const Camera cam(s, 120, 80);
        for (double px : {0.0, 13.25, 60.0, 119.9})
            for (double py : {0.0, 41.5, 79.99}) {
                const Ray r = cam.ray_through(px, py);
                const auto sp = cam.project(r.at(6.5));
                ASSERT_TRUE(sp);
                EXPECT_NEAR(sp->x, px, 1e-9);
                EXPECT_NEAR(sp->y, py, 1e-9);
            }
    }
}

TEST(Camera, PerspectiveProjectRejectsPointsBehindTheEye) {
    const Camera cam(looking_down_minus_z(Projection::perspective), 10, 10);
    EXPECT_FALSE(cam.project({0, 0, 11}).has_value());
    EXPECT_FALSE(cam.project({1, 1, 10}).has_value());  // on the eye plane
    EXPECT_TRUE(cam.project({0, 0, 9.999}).has_value());
}

TEST(Camera, OrthographicRaysAreParallelAndSpacedByViewHeight) {
    const Camera cam(looking_down_minus_z(Projection::orthographic), 8, 4);  // view 4 high, 8 wide
    const Ray a = cam.ray_through(0.5, 0.5);
    const Ray b = cam.ray_through(7.5, 3.5);
    expect_near(a.direction, {0, 0, -1});
    expect_near(b.direction, {0, 0, -1});
    expect_near(a.origin, {-3.5, 1.5, 10});
    expect_near(b.origin, {3.5, -1.5, 10});
}

TEST(Camera, OrthographicProjectAcceptsPointsBehindTheEye) {
    const Camera cam(looking_down_minus_z(Projection::orthographic), 8, 4);
    const auto p = cam.project({1.0, 0.0, 20.0});
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x, 5.0, 1e-12);  // half width 4: x = 1 is an eighth of the way right
    EXPECT_LT(p->depth, 0.0);
}

TEST(Camera, RejectsSettingsThatDescribeNoCamera) {
    CameraSettings s = looking_down_minus_z(Projection::perspective);
    s.look_at = s.eye;
    EXPECT_THROW(Camera(s, 10, 10), std::invalid_argument);
    s = looking_down_minus_z(Projection::perspective);
    s.up = {0, 0, 1};  // parallel to the view
    EXPECT_THROW(Camera(s, 10, 10), std::invalid_argument);
    s = looking_down_minus_z(Projection::perspective);
    s.fov_degrees = 180.0;
    EXPECT_THROW(Camera(s, 10, 10), std::invalid_argument);
    s.fov_degrees = 0.0;
    EXPECT_THROW(Camera(s, 10, 10), std::invalid_argument);
    s = looking_down_minus_z(Projection::orthographic);
    s.view_height = -1.0;
    EXPECT_THROW(Camera(s, 10, 10), std::invalid_argument);
    EXPECT_THROW(Camera(looking_down_minus_z(Projection::perspective), 0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace hexray

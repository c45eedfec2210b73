// A camera without [camera] frames the scene's bounds (ParaView's Reset
// Camera): the bounding sphere lies inside the view, or inside the part of it
// a legend leaves free, and touches its tighter pair of edges.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/camera_framing.h"

namespace hexray {
namespace {

Bounds box(glm::dvec3 lo, glm::dvec3 hi) {
    Bounds b;
    b.add(lo);
    b.add(hi);
    return b;
}

CameraSettings lens(Projection projection) {
    CameraSettings s;
    s.projection = projection;
    s.fov_degrees = 30.0;
    return s;
}

// How far the sphere's projection reaches, as [x0, x1] × [y0, y1] in
// pixels, from points on its silhouette (many points on the sphere).
ScreenRegion projected_sphere(const Camera& camera, const glm::dvec3& c, double r) {
    ScreenRegion s{1e300, 1e300, -1e300, -1e300};
    constexpr int n = 180;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
            const double phi = std::numbers::pi * i / n, theta = std::numbers::pi * j / n;
            const glm::dvec3 p = c + r * glm::dvec3(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta),
                                                    std::cos(phi));
            const auto q = camera.project(p);
            EXPECT_TRUE(q.has_value());
            if (!q) continue;
            s.x0 = std::min(s.x0, q->x), s.x1 = std::max(s.x1, q->x);
            s.y0 = std::min(s.y0, q->y), s.y1 = std::max(s.y1, q->y);
        }
    return s;
}

void expect_sphere_framed(Projection projection, const std::string& view, int width, int height,
                          const ScreenRegion& region) {
    SCOPED_TRACE(view);
    const Bounds b = box({-7.8, 0.0, 0.0}, {14.4, 8.3, 5.7});  // the blunt fin's bounds
    CameraFraming framing;
    framing.view = view;
    const CameraSettings s = frame_bounds(b, framing, lens(projection), width, height, region);
    const Camera camera(s, width, height);
    const ScreenRegion seen = projected_sphere(camera, b.center(), b.radius());
    const double slack = 0.02;  // pixels: the sampled silhouette is just inside the true one
    EXPECT_GE(seen.x0, region.x0 - slack);
    EXPECT_LE(seen.x1, region.x1 + slack);
    EXPECT_GE(seen.y0, region.y0 - slack);
    EXPECT_LE(seen.y1, region.y1 + slack);
    // Tight along one axis: the sphere touches two opposite edges.
    const bool tight_x = std::abs(seen.x0 - region.x0) < 0.5 && std::abs(seen.x1 - region.x1) < 0.5;
    const bool tight_y = std::abs(seen.y0 - region.y0) < 0.5 && std::abs(seen.y1 - region.y1) < 0.5;
    EXPECT_TRUE(tight_x || tight_y) << seen.x0 << " " << seen.x1 << " " << seen.y0 << " " << seen.y1;
    // Centred in the other: equal margins (equal in angle off the centre,
    // which off the image's centre is nearly equal in pixels).
    EXPECT_NEAR(seen.x0 - region.x0, region.x1 - seen.x1, 0.01 * (region.x1 - region.x0));
    EXPECT_NEAR(seen.y0 - region.y0, region.y1 - seen.y1, 0.01 * (region.y1 - region.y0));
}

TEST(CameraFraming, PerspectiveFitsTheBoundingSphereInTheWholeImage) {
    for (const char* view : {"iso", "+x", "-x", "+y", "-y", "+z", "-z"})
        expect_sphere_framed(Projection::perspective, view, 640, 480, {0, 0, 640, 480});
}

TEST(CameraFraming, PerspectiveFitsTheSphereInTheRegionALegendLeaves) {
    for (const char* view : {"iso", "-z"}) {
        expect_sphere_framed(Projection::perspective, view, 640, 480, {0, 0, 520, 480});
        expect_sphere_framed(Projection::perspective, view, 300, 600, {0, 0, 220, 600});
        expect_sphere_framed(Projection::perspective, view, 600, 400, {0, 0, 600, 330});
    }
}

TEST(CameraFraming, OrthographicFitsTheSphereToo) {
    for (const char* view : {"iso", "+y"}) {
        expect_sphere_framed(Projection::orthographic, view, 640, 480, {0, 0, 640, 480});
        expect_sphere_framed(Projection::orthographic, view, 640, 480, {0, 0, 520, 480});
    }
}

TEST(CameraFraming, ParaViewsDistanceForAWholeSquareImage) {
    // Reset Camera: distance r / sin(fov / 2) from the centre, looking at it.
    const Bounds b = box({-1.0, -2.0, -3.0}, {1.0, 2.0, 3.0});
    CameraFraming framing;
    framing.view = "-z";
    const CameraSettings s = frame_bounds(b, framing, lens(Projection::perspective), 100, 100, {0, 0, 100, 100});
    const double r = std::sqrt(14.0), d = r / std::sin(15.0 * std::numbers::pi / 180.0);
    EXPECT_NEAR(s.eye.x, 0.0, 1e-12);
    EXPECT_NEAR(s.eye.y, 0.0, 1e-12);
    EXPECT_NEAR(s.eye.z, d, 1e-12);
    EXPECT_NEAR(glm::length(s.look_at - b.center()), 0.0, 1e-12);
    EXPECT_EQ(s.up, glm::dvec3(0.0, 1.0, 0.0));
}

TEST(CameraFraming, NamedViewsLookAlongTheirAxis) {
    const Bounds b = box({0.0, 0.0, 0.0}, {2.0, 2.0, 2.0});
    const auto direction = [&](const char* view) {
        CameraFraming f;
        f.view = view;
        const CameraSettings s = frame_bounds(b, f, lens(Projection::perspective), 64, 64, {0, 0, 64, 64});
        return glm::normalize(s.look_at - s.eye);
    };
    EXPECT_NEAR(glm::distance(direction("+x"), glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(direction("-y"), glm::dvec3(0, -1, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(direction("-z"), glm::dvec3(0, 0, -1)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(direction("iso"), glm::normalize(glm::dvec3(-1, -1, -1))), 0.0, 1e-12);
}

TEST(CameraFraming, AzimuthTurnsTheEyeAboutUpAndElevationRaisesIt) {
    const Bounds b = box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0});
    CameraFraming f;
    f.view = "-z";  // eye on +z, up +y
    f.azimuth = 90.0;
    CameraSettings s = frame_bounds(b, f, lens(Projection::perspective), 64, 64, {0, 0, 64, 64});
    // Right-handed about +y: the eye at +z goes to +x.
    EXPECT_GT(s.eye.x, 1.0);
    EXPECT_NEAR(s.eye.z, 0.0, 1e-9);
    f.azimuth = 0.0;
    f.elevation = 90.0;
    s = frame_bounds(b, f, lens(Projection::perspective), 64, 64, {0, 0, 64, 64});
    EXPECT_GT(s.eye.y, 1.0);
    EXPECT_NEAR(s.eye.z, 0.0, 1e-9);
    EXPECT_NO_THROW(Camera(s, 64, 64));  // up turned with the eye: not parallel to the view
}

TEST(CameraFraming, ZoomComesCloser) {
    const Bounds b = box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0});
    CameraFraming f;
    const CameraSettings far = frame_bounds(b, f, lens(Projection::perspective), 64, 64, {0, 0, 64, 64});
    f.zoom = 2.0;
    const CameraSettings near = frame_bounds(b, f, lens(Projection::perspective), 64, 64, {0, 0, 64, 64});
    EXPECT_NEAR(glm::length(near.eye - b.center()), 0.5 * glm::length(far.eye - b.center()), 1e-12);
    const CameraSettings ortho = frame_bounds(b, f, lens(Projection::orthographic), 64, 64, {0, 0, 64, 64});
    EXPECT_NEAR(ortho.view_height, b.radius(), 1e-12);  // 2r at zoom 1, halved
}

TEST(CameraFraming, EmptyBoundsKeepTheLensAndBadRequestsThrow) {
    CameraFraming f;
    const CameraSettings base = lens(Projection::perspective);
    EXPECT_EQ(frame_bounds(Bounds{}, f, base, 8, 8, {0, 0, 8, 8}).eye, base.eye);
    f.view = "sideways";
    EXPECT_THROW(frame_bounds(Bounds{}, f, base, 8, 8, {0, 0, 8, 8}), std::invalid_argument);
    f.view = "iso";
    f.zoom = 0.0;
    EXPECT_THROW(frame_bounds(Bounds{}, f, base, 8, 8, {0, 0, 8, 8}), std::invalid_argument);
    EXPECT_FALSE(named_view("+w").has_value());
    EXPECT_EQ(named_view_choices(), "\"iso\", \"+x\", \"-x\", \"+y\", \"-y\", \"+z\", \"-z\"");
}

}  // namespace
}  // namespace hexray

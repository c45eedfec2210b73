#include "primitives/screen_footprint.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "primitives/ray_triangle.h"

namespace hexray {
namespace {

// Orthographic down −z over a 10 × 10 image 10 units high: world (x − 5, 5 − y, z) lands on pixel coordinates (x, y).
Camera flat_camera() {
    CameraSettings s;
    s.projection = Projection::orthographic;
    s.eye = {0.0, 0.0, 10.0};
    s.look_at = {0.0, 0.0, 0.0};
    s.view_height = 10.0;
    return Camera(s, 10, 10);
}

ScreenFootprint footprint_of(const Camera& camera, const std::vector<glm::dvec3>& points) {
    FootprintBuilder b(camera);
    for (const auto& p : points) b.add(footprint_point(camera, p));
    return b.finish();
}

TEST(ScreenFootprint, CoversTheProjectedPointsWithAMargin) {
    const Camera camera = flat_camera();
    const ScreenFootprint f = footprint_of(camera, {{2.5 - 5, 5 - 3.0, 0}, {7.2 - 5, 5 - 5.9995, 0}});
    EXPECT_EQ(f.column_min, 2);
    EXPECT_EQ(f.column_max, 7);
    EXPECT_EQ(f.row_min, 2);  // 3.0 sits on a row boundary: both rows
    EXPECT_EQ(f.row_max, 6);  // 5.9995 is within the margin of row 6
    EXPECT_TRUE(f.covers(5, 4));
    EXPECT_FALSE(f.covers(8, 4));
}

TEST(ScreenFootprint, ClipsToTheScreenAndDropsWhatIsOff) {
    const Camera camera = flat_camera();
    const ScreenFootprint f = footprint_of(camera, {{-55, 8, 0}, {-1, -1e300, 0}});
    EXPECT_EQ(f.column_min, 0);
    EXPECT_EQ(f.column_max, 4);
    EXPECT_EQ(f.row_min, 0);
    EXPECT_EQ(f.row_max, 9);
    EXPECT_TRUE(footprint_of(camera, {{6, 3, 0}, {7, 2, 0}}).empty());
}

TEST(ScreenFootprint, NothingAtOrBehindTheEyePlaneHasAFootprint) {
    CameraSettings s;  // perspective, eye at z = 10 looking down −z
    const Camera perspective(s, 16, 8);
    EXPECT_TRUE(footprint_of(perspective, {{0, 0, 11}, {1, 1, 12}, {-3, 2, 10}}).empty());
    const Camera orthographic = flat_camera();
    EXPECT_TRUE(footprint_of(orthographic, {{0, 0, 11}, {1, 1, 12}, {-3, 2, 10}}).empty());
}

TEST(ScreenFootprint, AnElementAcrossTheEyePlaneIsClippedThere) {
    CameraSettings s;  // perspective, eye at z = 10 looking down −z, 30° field of view
    const Camera camera(s, 16, 16);
    // A segment from in front of the eye, right of and above it, to behind
    // it and further right: its part in front runs off the screen's right and
    // top edges only.
    const ScreenFootprint right = footprint_of(camera, {{0.5, 0.3, 5.0}, {3.0, 0.3, 12.0}});
    EXPECT_FALSE(right.empty());
    EXPECT_EQ(right.column_max, 15);
    EXPECT_GT(right.column_min, 8);
    EXPECT_EQ(right.row_min, 0);
    EXPECT_LT(right.row_max, 8);
    // Wholly to the left of the view, though across the eye plane: nothing.
    EXPECT_TRUE(footprint_of(camera, {{-5.0, 0.0, 5.0}, {-3.0, 0.0, 12.0}}).empty());
    // Around the eye: the whole screen.
    const ScreenFootprint around = footprint_of(camera, {{-1, -1, 9}, {1, -1, 9}, {0, 1, 9}, {0, 0, 11}});
    EXPECT_EQ(around.column_min, 0);
    EXPECT_EQ(around.column_max, 15);
    EXPECT_EQ(around.row_min, 0);
    EXPECT_EQ(around.row_max, 15);
}

// Every pixel whose ray hits an element is covered by its footprint: random
// triangles and parallelepipeds about the eye (many across its plane), seen
// by perspective and orthographic cameras, against every pixel's ray.
TEST(ScreenFootprint, IsConservativeForRandomElementsAboutTheEye) {
    std::mt19937_64 random(20261216);
    std::uniform_real_distribution<double> coordinate(-3.0, 3.0), size(0.05, 2.0);
    const int n = 24;
    for (Projection projection : {Projection::perspective, Projection::orthographic}) {
        CameraSettings s;
        s.projection = projection;
        s.eye = {0.0, 0.0, 0.0};
        s.look_at = {1.0, 0.2, -0.1};
        s.up = {0.0, 0.0, 1.0};
        s.fov_degrees = 60.0;
        s.view_height = 4.0;
        const Camera camera(s, n, n);
        int hit_pixels = 0, covered_pixels = 0;
        for (int element = 0; element < 400; ++element) {
            const glm::dvec3 origin(coordinate(random), coordinate(random), coordinate(random));
            std::vector<glm::dvec3> points;
            std::vector<std::array<glm::dvec3, 3>> triangles;
            const auto axis = [&] { return size(random) * glm::normalize(glm::dvec3(coordinate(random), coordinate(random), coordinate(random))); };
            if (element % 2 == 0) {
                points = {origin, origin + axis(), origin + axis()};
                triangles.push_back({points[0], points[1], points[2]});
            } else {
                const glm::dvec3 a = axis(), b = axis(), c = axis();
                for (int corner = 0; corner < 8; ++corner)
                    points.push_back(origin + double(corner & 1) * a + double((corner >> 1) & 1) * b + double((corner >> 2) & 1) * c);
                const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
                for (const auto& f : faces) {
                    triangles.push_back({points[f[0]], points[f[1]], points[f[2]]});
                    triangles.push_back({points[f[0]], points[f[2]], points[f[3]]});
                }
            }
            const ScreenFootprint footprint = footprint_of(camera, points);
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const RayTriangleFrame frame(camera.ray_through(x + 0.5, y + 0.5));
                    bool hit = false;
                    for (const auto& t : triangles) hit = hit || intersect_triangle(frame, t[0], t[1], t[2]).has_value();
                    if (!hit) continue;
                    ++hit_pixels;
                    if (footprint.covers(x, y)) ++covered_pixels;
                    else ADD_FAILURE() << "element " << element << " misses pixel " << x << "," << y;
                }
        }
        EXPECT_GT(hit_pixels, 1000);  // the test tests something
        EXPECT_EQ(covered_pixels, hit_pixels);
    }
}

}  // namespace
}  // namespace hexray

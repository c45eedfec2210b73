#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include <tbb/global_control.h>

#include "composite/shading.h"
#include "io/image_file.h"
#include "primitives/shapes.h"
#include "primitives/triangle_mesh.h"
#include "scanline/frame.h"
#include "support/test_files.h"

namespace hexray {
namespace {

// A triangle far larger than the view, in the plane z = 0, facing +z.
MeshData big_triangle() {
    MeshData m;
    m.positions = {{-50, -50, 0}, {50, -50, 0}, {0, 80, 0}};
    m.triangles = {{0, 1, 2}};
    return m;
}

Scene scene_looking_down_z(Projection projection, int width, int height) {
    Scene s;
    s.image.width = width;
    s.image.height = height;
    s.camera.projection = projection;
    s.camera.eye = {0.3, -0.2, 8.0};
    s.camera.look_at = {0.0, 0.0, 0.0};
    s.camera.up = {0, 1, 0};
    s.camera.fov_degrees = 40.0;
    s.camera.view_height = 6.0;
    return s;
}

std::filesystem::path temp_file(const std::string& name) {
    return hexray::test::test_folder("hexray_frame") / name;
}

TEST(Frame, OneTriangleUnderADirectionalLightMatchesLambertInEXR) {
    Scene s = scene_looking_down_z(Projection::orthographic, 48, 32);
    const glm::dvec3 albedo{0.8, 0.6, 0.4};
    s.objects.push_back(std::make_unique<TriangleMesh>(big_triangle(), Transform(), albedo));
    Light sun;
    sun.direction = {0.3, -0.4, -1.0};
    sun.intensity = 0.9;
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 0.05;
    s.lights = {sun, ambient};
    const Image rendered = render_frame(s);
    const auto path = temp_file("lambert.exr");
    write_image(path, rendered);
    const Image image = read_image(path);

    // The camera is tilted; every pixel still sees the plane, with n = +z.
    const double cosine = glm::dot(glm::dvec3(0, 0, 1), -glm::normalize(sun.direction));
    const glm::dvec3 expected = albedo * (0.05 + 0.9 * cosine);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec4 p = image.at(x, y);
            ASSERT_NEAR(p.x, expected.x, 1e-6) << x << "," << y;
            ASSERT_NEAR(p.y, expected.y, 1e-6);
            ASSERT_NEAR(p.z, expected.z, 1e-6);
            ASSERT_EQ(p.w, 1.0f);
        }
}

TEST(Frame, PointLightShadingFollowsEachHitPosition) {
    Scene s = scene_looking_down_z(Projection::perspective, 40, 30);
    const glm::dvec3 albedo{1.0, 0.5, 0.25};
    s.objects.push_back(std::make_unique<TriangleMesh>(big_triangle(), Transform(), albedo));
    Light bulb;
    bulb.type = Light::Type::point;
    bulb.position = {1.0, 2.0, 3.0};
    s.lights = {bulb};
    const Image image = render_frame(s);
    const Camera camera(s.camera, 40, 30);
    for (int y = 0; y < 30; y += 7)
        for (int x = 0; x < 40; x += 5) {
            const Ray r = camera.ray_through(x + 0.5, y + 0.5);
            const glm::dvec3 hit = r.at(-r.origin.z / r.direction.z);
            const double cosine = glm::normalize(bulb.position - hit).z;
            EXPECT_NEAR(image.at(x, y).x, albedo.x * cosine, 1e-6);
            EXPECT_NEAR(image.at(x, y).z, albedo.z * cosine, 1e-6);
        }
}

TEST(Frame, TheFrameHoldsNoBackgroundUntilItIsAdded) {
    Scene s = scene_looking_down_z(Projection::orthographic, 16, 16);
    s.image.background = {0.1, 0.2, 0.3};
    MeshData small;
    small.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    small.triangles = {{0, 1, 2}};
    s.objects.push_back(std::make_unique<TriangleMesh>(small, Transform(), glm::dvec3(1.0)));
    s.lights = {};
    Image image = render_frame(s);
    // Premultiplied, without the background: an empty pixel is all zero.
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f));
    add_background(image, s.image.background);
    const glm::vec4 corner = image.at(0, 0);
    EXPECT_FLOAT_EQ(corner.x, 0.1f);
    EXPECT_FLOAT_EQ(corner.y, 0.2f);
    EXPECT_FLOAT_EQ(corner.z, 0.3f);
    EXPECT_EQ(corner.w, 1.0f) << "the picture is opaque";
    // No lights: the triangle is black but opaque, hiding the background.
    const glm::vec4 centre = image.at(8, 8);
    EXPECT_EQ(centre, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

Scene mixed_scene(int samples) {
    Scene s = scene_looking_down_z(Projection::perspective, 37, 29);
    s.image.samples_per_pixel = samples;
    s.objects.push_back(std::make_unique<TriangleMesh>(make_sphere(1.2, 24), Transform(), glm::dvec3(0.9, 0.2, 0.2)));
    s.objects.push_back(std::make_unique<TriangleMesh>(make_box({1, 1, 1}), Transform::translate({1.5, 0.5, 0.5}),
                                                       glm::dvec3(0.2, 0.5, 0.9)));
    s.objects.push_back(std::make_unique<TriangleMesh>(make_plane({8, 8}), Transform::rotate({1, 0, 0}, 90.0),
                                                       glm::dvec3(0.6)));
    Light sun;
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 0.1;
    s.lights = {sun, ambient};
    return s;
}

bool identical(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), sizeof(float) * 4 * a.width() * a.height()) == 0;
}

TEST(Frame, ImageIsBitIdenticalForAnyThreadCount) {
    for (int samples : {1, 5}) {
        Scene s = mixed_scene(samples);
        Image reference;
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            reference = render_frame(s);
        }
        for (std::size_t threads : {2u, 3u, 8u}) {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
            EXPECT_TRUE(identical(reference, render_frame(s))) << threads << " threads, " << samples << " spp";
        }
    }
}

TEST(Frame, NearerMeshWinsWhateverTheSceneOrder) {
    // A red square at z = 1 in front of a blue one at z = 0, listed both ways.
    MeshData square;
    square.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    square.triangles = {{0, 1, 2}, {0, 2, 3}};
    for (bool red_first : {true, false}) {
        Scene s = scene_looking_down_z(Projection::orthographic, 9, 9);
        Light ambient;
        ambient.type = Light::Type::ambient;
        s.lights = {ambient};
        auto red = std::make_unique<TriangleMesh>(square, Transform::translate({0, 0, 1}), glm::dvec3(1, 0, 0));
        auto blue = std::make_unique<TriangleMesh>(square, Transform::scale({2, 2, 1}), glm::dvec3(0, 0, 1));
        if (red_first) {
            s.objects.push_back(std::move(red));
            s.objects.push_back(std::move(blue));
        } else {
            s.objects.push_back(std::move(blue));
            s.objects.push_back(std::move(red));
        }
        const Image image = render_frame(s);
        EXPECT_EQ(image.at(4, 4), glm::vec4(1, 0, 0, 1)) << red_first;
    }
}

TEST(Frame, SupersamplingAveragesAnEdge) {
    // An orthographic half-plane edge through the middle of a pixel column: with
    // many samples the column's pixels are close to half covered.
    Scene s = scene_looking_down_z(Projection::orthographic, 8, 8);
    s.camera.eye = {0, 0, 5};
    s.camera.view_height = 8.0;  // one pixel per unit; pixel 4 spans x in [0, 1]
    s.image.samples_per_pixel = 64;
    MeshData half;
    half.positions = {{0.5, -100, 0}, {100, -100, 0}, {100, 100, 0}, {0.5, 100, 0}};
    half.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.objects.push_back(std::make_unique<TriangleMesh>(half, Transform(), glm::dvec3(1.0)));
    Light ambient;
    ambient.type = Light::Type::ambient;
    s.lights = {ambient};
    const Image image = render_frame(s);
    EXPECT_NEAR(image.at(4, 3).w, 0.5, 1.0 / 64 + 1e-9);
    EXPECT_EQ(image.at(5, 3).w, 1.0f);
    EXPECT_EQ(image.at(3, 3).w, 0.0f);
}

TEST(Frame, StatsCountRaysAndOnlyTheCandidateTests) {
    Scene s = scene_looking_down_z(Projection::orthographic, 60, 60);
    s.camera.eye = {0, 0, 5};
    s.camera.view_height = 60.0;  // one unit per pixel
    MeshData small;               // covers a handful of pixels
    small.positions = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}};
    small.triangles = {{0, 1, 2}};
    s.objects.push_back(std::make_unique<TriangleMesh>(small, Transform(), glm::dvec3(1.0)));
    s.render.adaptive_tolerance = 0.0;  // every pixel traced
    FrameStats stats;
    render_frame(s, &stats);
    EXPECT_EQ(stats.rays, 3600u);
    EXPECT_EQ(stats.pixels_traced, 3600u);
    // The footprint spans x, y in [30, 33] plus the margin: 5 × 5 pixels at most.
    EXPECT_GE(stats.element_tests, 9u);
    EXPECT_LE(stats.element_tests, 25u);
}

TEST(Frame, AdaptiveRefinementTracesEverySurfacePixelAndInterpolatesTheRest) {
    Scene s = mixed_scene(1);
    const Image exact = [&] {
        Scene every_pixel = mixed_scene(1);
        every_pixel.render.adaptive_tolerance = 0.0;
        return render_frame(every_pixel);
    }();
    FrameStats stats;
    const Image adaptive = render_frame(s, &stats);
    EXPECT_TRUE(identical(exact, adaptive)) << "meshes have sharp features: every pixel they reach is traced";

    // An empty scene is all background: a block's corners and centre are
    // all the frame traces.
    Scene empty = scene_looking_down_z(Projection::perspective, 33, 17);
    FrameStats empty_stats;
    const Image background = render_frame(empty, &empty_stats);
    EXPECT_LT(empty_stats.pixels_traced, 33u * 17u / 4u);
    for (int y = 0; y < 17; ++y)
        for (int x = 0; x < 33; ++x) EXPECT_EQ(background.at(x, y), glm::vec4(0.0f)) << x << ", " << y;
}

TEST(Frame, ProgressReachesEveryRow) {
    Scene s = mixed_scene(1);
    int last = 0, calls = 0;
    render_frame(s, nullptr, [&](int done, int total) {
        EXPECT_EQ(total, 29);
        EXPECT_GT(done, last);
        last = done;
        ++calls;
    });
    EXPECT_EQ(last, 29);
    EXPECT_EQ(calls, 4);  // bands of 8 rows
}

}  // namespace
}  // namespace hexray

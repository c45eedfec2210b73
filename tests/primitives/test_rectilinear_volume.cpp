// RectilinearVolume on its own and in mixed scenes: Beer–Lambert slabs,
// isosurface placement, empty nodes, empty-space skipping, order independence.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "composite/sample_mix.h"
#include "grid/rectilinear_sampler.h"
#include "primitives/rectilinear_volume.h"
#include "primitives/triangle_mesh.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

// A grid over [0,1]² × [0, depth] with a field of `value` everywhere.
std::shared_ptr<RectilinearGrid> constant_grid(double depth, float value, std::size_t n = 3) {
    const double h = 1.0 / static_cast<double>(n - 1);
    auto grid = std::make_shared<RectilinearGrid>(
        RectilinearGrid::uniform({n, n, n}, glm::dvec3(0.0), glm::dvec3(h, h, depth * h)));
    grid->add_field("value", std::vector<float>(grid->node_count(), value));
    return grid;
}

VolumeStyle constant_style(double opacity, glm::dvec3 color = glm::dvec3(1.0, 0.5, 0.25)) {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, color}, {1.0, color}}, {{0.0, opacity}, {1.0, opacity}});
    return style;
}

RectilinearVolumeSettings settings(double step = 0.0) {
    RectilinearVolumeSettings s;
    s.field = "value";
    s.step = step;
    return s;
}

// An orthographic camera looking down -z onto the unit square from z = 10.
Scene looking_down(int size = 8) {
    Scene s;
    s.image.width = s.image.height = size;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced: the tests check each ray
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {0.5, 0.5, 10.0};
    s.camera.look_at = {0.5, 0.5, 0.0};
    s.camera.view_height = 0.8;  // every pixel sees the square's inside
    s.render.opacity_threshold = 1.0;
    return s;
}

TEST(RectilinearVolume, ConstantSlabTransmitsExpOfMinusSigmaL) {
    const double sigma = 0.7, depth = 2.5;
    const double unit_opacity = 1.0 - std::exp(-sigma);  // a slab of 1 unit
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
    for (double step : {0.5, 0.1, 0.01, 0.37}) {
        Scene s = looking_down(4);
        s.render.integration = integration;
        s.objects.push_back(std::make_unique<RectilinearVolume>(constant_grid(depth, 0.5f), settings(step),
                                                                Transform(), constant_style(unit_opacity)));
        const Image image = render_frame(s);
        const double transmittance = std::exp(-sigma * depth);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) {
                ASSERT_NEAR(image.at(x, y).w, 1.0 - transmittance, 1e-6) << "step " << step;
                ASSERT_NEAR(image.at(x, y).x, 1.0 * (1.0 - transmittance), 1e-6);
                ASSERT_NEAR(image.at(x, y).y, 0.5 * (1.0 - transmittance), 1e-6);
            }
    }
}

TEST(RectilinearVolume, OpacityUnitScalesTheSlab) {
    // The same table opacity per 2 units: half the optical depth.
    Scene s = looking_down(2);
    VolumeStyle style = constant_style(0.5);
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.5}}, 2.0);
    s.objects.push_back(std::make_unique<RectilinearVolume>(constant_grid(3.0, 0.5f), settings(0.1), Transform(), style));
    const Image image = render_frame(s);
    EXPECT_NEAR(image.at(0, 0).w, 1.0 - std::pow(0.5, 1.5), 1e-6);
}

TEST(RectilinearVolume, PlacementMovesAndScalesTheBox) {
    // Scaled by 2 along z: twice the path, twice the optical depth.
    Scene s = looking_down(2);
    const double sigma = 0.3;
    s.objects.push_back(std::make_unique<RectilinearVolume>(constant_grid(1.0, 0.5f), settings(0.05),
                                                            Transform::scale({1, 1, 2}).then(Transform::translate({0, 0, -5})),
                                                            constant_style(1.0 - std::exp(-sigma))));
    const Image image = render_frame(s);
    EXPECT_NEAR(image.at(1, 1).w, 1.0 - std::exp(-2.0 * sigma), 1e-6);
}

TEST(RectilinearVolume, AMeshPlaneInsideTheVolumeEndsTheRayBehindTheComposite) {
    const double sigma = 0.4, depth = 3.0, plane_z = 1.2;  // the ray enters at z = 3
    Scene s = looking_down(4);
    s.objects.push_back(std::make_unique<RectilinearVolume>(constant_grid(depth, 0.5f), settings(0.1), Transform(),
                                                            constant_style(1.0 - std::exp(-sigma), glm::dvec3(0, 1, 0))));
    MeshData plane;
    plane.positions = {{-1, -1, plane_z}, {2, -1, plane_z}, {2, 2, plane_z}, {-1, 2, plane_z}};
    plane.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.objects.push_back(std::make_unique<TriangleMesh>(plane, Transform(), glm::dvec3(1, 0, 0)));
    Light ambient;
    ambient.type = Light::Type::ambient;
    s.lights = {ambient};
    const Image image = render_frame(s);
    const double a = 1.0 - std::exp(-sigma * (depth - plane_z));
    const glm::vec4 p = image.at(2, 1);
    EXPECT_NEAR(p.x, 1.0 - a, 1e-6);  // the red plane behind the green medium
    EXPECT_NEAR(p.y, a, 1e-6);
    EXPECT_NEAR(p.w, 1.0, 1e-12);
}

TEST(RectilinearVolume, CellsTouchingAnEmptyNodeAreTransparent) {
    // 3 × 3 × 5 nodes over depth 4 (cells 1 deep); the node layer at z = 2
    // is empty, so the two cell layers around it show nothing.
    auto grid = std::make_shared<RectilinearGrid>(RectilinearGrid::uniform({3, 3, 5}, glm::dvec3(0.0), {0.5, 0.5, 1.0}));
    grid->add_field("value", std::vector<float>(grid->node_count(), 0.5f));
    for (std::size_t j = 0; j < 3; ++j)
        for (std::size_t i = 0; i < 3; ++i) grid->set_valid(grid->node_index(i, j, 2), false);
    const double sigma = 0.5;
    Scene s = looking_down(2);
    s.objects.push_back(std::make_unique<RectilinearVolume>(grid, settings(0.01), Transform(),
                                                            constant_style(1.0 - std::exp(-sigma))));
    const Image image = render_frame(s);
    EXPECT_NEAR(image.at(0, 0).w, 1.0 - std::exp(-sigma * 2.0), 2e-3);  // 2 of 4 units; 0.01 steps at the edges
    EXPECT_TRUE(std::isfinite(image.at(0, 0).x));
}

std::shared_ptr<RectilinearGrid> sphere_distance_grid(std::size_t n) {
    const double h = 2.0 / static_cast<double>(n - 1);
    auto grid = std::make_shared<RectilinearGrid>(RectilinearGrid::uniform({n, n, n}, glm::dvec3(-1.0), glm::dvec3(h)));
    std::vector<float> values(grid->node_count());
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < n; ++i)
                values[grid->node_index(i, j, k)] = static_cast<float>(glm::length(grid->node_position(i, j, k)));
    grid->add_field("value", std::move(values));
    return grid;
}

// Integrates one ray through the volume as the walk does and returns the
// isosurface crossings' depths.
std::vector<double> crossings_along(const RectilinearVolume& volume, const Ray& ray, double dt,
                                    Integration integration = Integration::sampled) {
    IntersectionList list;
    volume.intersect(ray, std::vector<ElementId>{0}, 0, list);
    list.sort();
    if (list.size() != 2) return {};
    const Intersection entry = list.entries()[0];
    const IntegratorSetup setup({&volume}, integration, {}, SamplePositions{0.0, dt});
    RayIntegrator integrator(setup);
    integrator.keep_crossings(true);
    integrator.begin_ray(ray);
    integrator.enter({entry.t, 0, entry.element, 0.0});
    Pixel pixel(2.0);  // never opaque: every crossing is reached
    integrator.integrate(entry.t, list.entries()[1].t, pixel);
    return integrator.crossings();
}

class SphereIsosurface : public ::testing::Test {
protected:
    static constexpr std::size_t kNodes = 33;  // h = 1/16
    std::shared_ptr<RectilinearGrid> grid = sphere_distance_grid(kNodes);
    RectilinearSampler sampler{*grid};
    double h = 2.0 / (kNodes - 1);

    RectilinearVolume volume(double level) const {
        VolumeStyle style;
        style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});
        style.isosurfaces = {Isosurface{level, glm::dvec3(1.0), 1.0}};
        return RectilinearVolume(grid, settings(), Transform(), style);
    }
};

TEST_F(SphereIsosurface, CrossingsLandOnTheInterpolatedSurfaceAndNearTheRadius) {
    const double radius = 0.6;
    const RectilinearVolume v = volume(radius);
    int rays = 0;
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
    for (int a = 0; a < 40; ++a)
        for (double dt : {h / 2, h / 3, 0.37 * h}) {
            // Rays through the sphere at varied offsets and directions.
            const double angle = 0.157 * a;
            Ray ray;
            ray.direction = glm::normalize(glm::dvec3(std::cos(angle), std::sin(angle), 0.3 * std::sin(3.0 * angle)));
            const glm::dvec3 offset = glm::dvec3(-std::sin(angle), std::cos(angle), 0.1) * (0.4 * (a % 7) / 7.0);
            ray.origin = offset - 3.0 * ray.direction;
            const auto found = crossings_along(v, ray, dt, integration);
            ASSERT_EQ(found.size(), 2u) << "ray " << a << " dt " << dt;
            for (double t : found) {
                const glm::dvec3 p = ray.at(t);
                const double interpolated = *sampler.value(grid->field("value"), p, Interpolation::trilinear);
                EXPECT_NEAR(interpolated, radius, 1e-3 * h);
                // Trilinear interpolation of |x| errs by at most 3h²/(8r) in value.
                EXPECT_NEAR(glm::length(p), radius, 3.0 * h * h / (8.0 * radius) + 1e-3 * h);
            }
            ++rays;
        }
    EXPECT_EQ(rays, 240);
}

TEST_F(SphereIsosurface, ACrossingExactlyAtASampleOrACellFaceIsFoundOnce) {
    // Along the grid line y = z = 0 the interpolant is |x| exactly; a level of
    // 10h puts the crossings on nodes (cell faces), and a step of h puts them
    // on sample positions too.
    const double level = 10 * h;
    const RectilinearVolume v = volume(level);
    Ray ray;
    ray.origin = {-2.0, 0.0, 0.0};
    ray.direction = {1.0, 0.0, 0.0};
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
    for (double dt : {h, h / 2, h / 4, 0.3 * h}) {
        const auto found = crossings_along(v, ray, dt, integration);
        ASSERT_EQ(found.size(), 2u) << dt;
        EXPECT_NEAR(found[0], 2.0 - level, 1e-9);
        EXPECT_NEAR(found[1], 2.0 + level, 1e-9);
    }
}

TEST_F(SphereIsosurface, RaysMissingTheSphereFindNoCrossing) {
    const RectilinearVolume v = volume(0.3);
    Ray ray;
    ray.origin = {-2.0, 0.5, 0.1};
    ray.direction = {1.0, 0.0, 0.0};
    EXPECT_TRUE(crossings_along(v, ray, h / 2).empty());
    EXPECT_TRUE(crossings_along(v, ray, h / 2, Integration::preintegrated).empty());
}

TEST(RectilinearVolumeScene, OverlappingVolumesDoNotDependOnSceneOrder) {
    Image images[2];
    for (int order = 0; order < 2; ++order) {
        Scene s = looking_down(6);
        auto a = std::make_unique<RectilinearVolume>(constant_grid(2.0, 0.5f), settings(0.05), Transform(),
                                                     constant_style(0.3, {1, 0, 0}));
        auto b = std::make_unique<RectilinearVolume>(constant_grid(2.0, 0.5f), settings(0.05),
                                                     Transform::translate({0.2, 0.0, 1.0}), constant_style(0.6, {0, 0, 1}));
        if (order == 0) {
            s.objects.push_back(std::move(a));
            s.objects.push_back(std::move(b));
        } else {
            s.objects.push_back(std::move(b));
            s.objects.push_back(std::move(a));
        }
        images[order] = render_frame(s);
    }
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x)
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(images[0].at(x, y)[c], images[1].at(x, y)[c], 1e-6);
}

TEST(RectilinearVolumeScene, EmptySpaceSkippingChangesNothing) {
    auto grid = sphere_distance_grid(41);
    VolumeStyle style;
    // Only values near 0.3 are visible; most blocks map to zero opacity.
    style.transfer = TransferFunction({{0.0, glm::dvec3(1, 1, 0)}, {2.0, glm::dvec3(0, 1, 1)}},
                                      {{0.25, 0.0}, {0.3, 0.8}, {0.35, 0.0}});
    style.isosurfaces = {Isosurface{0.7, glm::dvec3(0.2, 0.4, 1.0), 0.5}};
    Image images[2];
    for (bool skip : {false, true}) {
        Scene s;
        s.image.width = s.image.height = 24;
        s.render.adaptive_tolerance = 0.0;  // every pixel traced: compared ray by ray
        s.camera.eye = {2.0, 1.5, 3.0};
        RectilinearVolumeSettings set = settings();
        set.skip_empty_space = skip;
        s.objects.push_back(std::make_unique<RectilinearVolume>(grid, set, Transform(), style));
        images[skip] = render_frame(s);
    }
    double coverage = 0.0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            coverage += images[1].at(x, y).w;
            for (int c = 0; c < 4; ++c) ASSERT_NEAR(images[0].at(x, y)[c], images[1].at(x, y)[c], 1e-6);
        }
    EXPECT_GT(coverage, 10.0);  // the image is not empty
}

TEST(RectilinearVolume, DefaultStepIsHalfTheSmallestWorldSpacing) {
    auto grid = std::make_shared<RectilinearGrid>(std::vector<double>{0, 1, 3}, std::vector<double>{0, 0.5, 0.75},
                                                  std::vector<double>{0, 2});
    grid->add_field("value");
    const RectilinearVolume v(grid, settings(), Transform::scale({1, 4, 1}), constant_style(0.5));
    EXPECT_DOUBLE_EQ(v.preferred_step(), 0.5 * 0.25 * 4);  // y's 0.25 gap, stretched ×4, vs x's 1
}

TEST(RectilinearVolume, FootprintCoversTheProjectedBox) {
    Scene s = looking_down(10);
    RectilinearVolume v(constant_grid(1.0, 0.5f), settings(), Transform(), constant_style(0.5));
    const Camera camera(s.camera, 10, 10);
    const auto footprints = v.prepare(camera);
    ASSERT_EQ(footprints.size(), 1u);
    EXPECT_EQ(footprints[0].column_min, 0);  // the box is larger than the view
    EXPECT_EQ(footprints[0].column_max, 9);
}

}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

TEST(RectilinearVolume, ColorFieldSetsColourWhileFieldSetsOpacity) {
    // Opacity from a constant field, colour from a field rising along x (R §7's
    // solid texturing): each column of pixels shows its own colour.
    auto grid = std::make_shared<RectilinearGrid>(RectilinearGrid::uniform({2, 2, 2}, glm::dvec3(0.0), glm::dvec3(1.0)));
    grid->add_field("density", std::vector<float>(8, 0.5f));
    std::vector<float> x_values(8);
    for (std::size_t n = 0; n < 8; ++n) x_values[n] = static_cast<float>(n % 2);  // 0 at x = 0, 1 at x = 1
    grid->add_field("temperature", x_values);
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(0, 0, 1)}, {1.0, glm::dvec3(1, 0, 0)}}, {{0.0, 0.5}, {1.0, 0.5}});
    RectilinearVolumeSettings s;
    s.field = "density";
    s.color_field = "temperature";
    s.step = 0.01;
    Scene scene;
    scene.image.width = 10;
    scene.image.height = 2;
    scene.render.adaptive_tolerance = 0.0;  // every pixel traced
    scene.camera.projection = Projection::orthographic;
    scene.camera.eye = {0.5, 0.5, 5.0};
    scene.camera.look_at = {0.5, 0.5, 0.0};
    scene.camera.view_height = 0.2;  // 10 × 2 pixels over x ∈ [0, 1]
    scene.objects.push_back(std::make_unique<RectilinearVolume>(grid, s, Transform(), style));
    const Image image = render_frame(scene);
    for (int x = 0; x < 10; ++x) {
        const double t = (x + 0.5) / 10.0;  // the colour field's value in that column
        const glm::vec4 p = image.at(x, 0);
        EXPECT_NEAR(p.w, 0.5, 1e-6);  // one unit of opacity 0.5
        EXPECT_NEAR(p.x / p.w, t, 1e-3) << x;
        EXPECT_NEAR(p.z / p.w, 1.0 - t, 1e-3) << x;
    }
}

}  // namespace
}  // namespace hexray

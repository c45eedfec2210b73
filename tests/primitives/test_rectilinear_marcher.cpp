// RectilinearMarcher, the rectilinear fast path: it must stand in for the
// general sampler — same positions, same pixels within float rounding (and
// the gradient's own difference when lit), the same isosurface crossings —
// and its empty-space skipping must never jump a visible sample.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "composite/ray_integrator.h"
#include "core/transform.h"
#include "primitives/rectilinear_volume.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

// An n³ grid over [-1, 1]³ whose "value" field is `value` at each node.
template <class Value>
std::shared_ptr<RectilinearGrid> cube_grid(std::size_t n, Value&& value) {
    const double h = 2.0 / static_cast<double>(n - 1);
    auto grid = std::make_shared<RectilinearGrid>(RectilinearGrid::uniform({n, n, n}, glm::dvec3(-1.0), glm::dvec3(h)));
    std::vector<float> values(grid->node_count());
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < n; ++i)
                values[grid->node_index(i, j, k)] = static_cast<float>(value(grid->node_position(i, j, k)));
    grid->add_field("value", std::move(values));
    return grid;
}

std::shared_ptr<RectilinearGrid> blobs(std::size_t n) {
    return cube_grid(n, [](const glm::dvec3& p) {
        const glm::dvec3 a = p - glm::dvec3(0.3, -0.2, 0.1), b = p + glm::dvec3(0.4, 0.3, 0.2);
        return std::exp(-3.0 * glm::dot(a, a)) + 0.7 * std::exp(-6.0 * glm::dot(b, b));
    });
}

VolumeStyle style(bool shading, bool isosurface) {
    VolumeStyle s;
    s.transfer = TransferFunction({{0.0, {0.2, 0.4, 1.0}}, {0.6, {1.0, 0.9, 0.2}}, {1.0, {1.0, 0.2, 0.1}}},
                                  {{0.35, 0.0}, {0.6, 0.5}, {1.0, 0.9}}, 0.5);
    s.shading = shading;
    if (isosurface) s.isosurfaces = {Isosurface{0.5, {0.9, 0.9, 0.9}, 0.4}};
    return s;
}

Scene scene(std::shared_ptr<RectilinearGrid> grid, const VolumeStyle& look, bool fast, bool skip,
            const Transform& placement = Transform(), Integration integration = Integration::sampled) {
    Scene s;
    s.image.width = s.image.height = 32;
    s.render.adaptive_tolerance = 0.0;
    s.render.integration = integration;
    s.camera.eye = {2.2, 1.4, 3.1};
    s.camera.fov_degrees = 40.0;
    s.lights = {Light{Light::Type::directional, {-0.4, -1.0, -0.6}, {}, 0.9, glm::dvec3(1.0)},
                Light{Light::Type::ambient, {}, {}, 0.3, glm::dvec3(1.0)}};
    RectilinearVolumeSettings set;
    set.field = "value";
    set.fast_march = fast;
    set.skip_empty_space = skip;
    s.objects.push_back(std::make_unique<RectilinearVolume>(std::move(grid), set, placement, look));
    return s;
}

double max_difference(const Image& a, const Image& b, double* coverage = nullptr) {
    double worst = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (coverage) *coverage += b.at(x, y).w;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, double(std::abs(a.at(x, y)[c] - b.at(x, y)[c])));
        }
    return worst;
}

Image render(Scene s) { return render_frame(s); }

TEST(RectilinearMarcher, IndexStepsLandOnTheDirectlyEvaluatedPositions) {
    const Transform placement(glm::dmat4(glm::dvec4(0.0, 1.3, 0.0, 0.0), glm::dvec4(-1.3, 0.0, 0.2, 0.0),
                                         glm::dvec4(0.0, 0.0, 0.9, 0.0), glm::dvec4(40.0, -7.0, 3.0, 1.0)));
    // A 256-node grid's index range, on a grid of any size: only the map matters.
    RectilinearGrid big = RectilinearGrid::uniform({256, 2, 2}, glm::dvec3(-1.0), glm::dvec3(2.0 / 255.0));
    big.add_field("value");
    const VolumeStyle look = style(false, false);  // outlives the marcher, which points to it
    const RectilinearMarcher marcher(big, big.field("value"), placement, look, false);
    Ray ray;
    ray.origin = placement.point(glm::dvec3(-1.2, -0.9, -1.1));
    ray.direction = glm::normalize(placement.vector(glm::dvec3(1.0, 0.8, 0.95)));
    const double dt = 0.5 * 1.3 * 2.0 / 255.0 * 0.37, t_first = 0.123;
    const IndexRay index = marcher.index_ray(ray, t_first, dt);
    double worst = 0.0;
    for (int j = 0; j < 4000; ++j) {
        const glm::dvec3 direct =
            (placement.inverse_point(ray.at(t_first + j * dt)) - big.bounds_min()) * (255.0 / 2.0);
        const glm::dvec3 stepped(index.at(j));
        // Float rounding of u0 + j·du: a few ulps of the index's size.
        const double bound = 8.0 * 0x1p-24 * (glm::length(direct) + j * glm::length(glm::dvec3(index.du)));
        EXPECT_LE(glm::length(stepped - direct), bound) << j;
        worst = std::max(worst, glm::length(stepped - direct));
    }
    EXPECT_LT(worst, 1e-3);  // voxels, over 4000 steps (about 1500 voxels)
}

// The lit nodes hold gradients taken to world units once (A^-T · diag(1 / h));
// on a linear field central differences are exact, so the world gradient
// anywhere is A^-T times the field's grid-space gradient.
TEST(RectilinearMarcher, WorldGradientsOfALinearFieldUnderAPlacement) {
    RectilinearGrid grid = RectilinearGrid::uniform({6, 9, 5}, glm::dvec3(-1.0, 0.5, 2.0), glm::dvec3(0.5, 0.25, 1.0));
    const glm::dvec3 slope(2.0, -3.0, 0.5);
    std::vector<float> values(grid.node_count());
    for (std::size_t n = 0; n < values.size(); ++n)
        values[n] = static_cast<float>(glm::dot(slope, grid.node_position(n % 6, (n / 6) % 9, n / 54)));
    grid.add_field("value", std::move(values));
    const Transform placement(glm::dmat4(glm::dvec4(0.0, 1.3, 0.0, 0.0), glm::dvec4(-0.7, 0.0, 0.2, 0.0),
                                         glm::dvec4(0.0, 0.0, 0.9, 0.0), glm::dvec4(4.0, -7.0, 3.0, 1.0)));
    const VolumeStyle look = style(true, false);
    const RectilinearMarcher marcher(grid, grid.field("value"), placement, look, false);
    const glm::dvec3 expected = glm::transpose(glm::dmat3(placement.inverse_matrix())) * slope;
    for (const glm::dvec3 u : {glm::dvec3(0.3, 0.2, 0.1), glm::dvec3(2.5, 4.75, 3.2), glm::dvec3(5.0, 8.0, 4.0)}) {
        const glm::dvec3 g = marcher.world_gradient(u);
        EXPECT_LT(glm::length(g - expected), 1e-5 * glm::length(expected)) << u.x << " " << u.y << " " << u.z;
    }
}

TEST(RectilinearMarcher, UnlitFramesMatchTheGeneralSampler) {
    auto grid = blobs(33);
    const Transform placement = Transform(glm::dmat4(glm::dvec4(1.2, 0.0, 0.0, 0.0), glm::dvec4(0.0, 0.0, -1.0, 0.0),
                                                     glm::dvec4(0.0, 1.1, 0.0, 0.0), glm::dvec4(0.1, 0.0, 0.2, 1.0)));
    for (const bool iso : {false, true}) {
        const Image slow = render(scene(grid, style(false, iso), false, false, placement));
        const Image fast = render(scene(grid, style(false, iso), true, true, placement));
        double coverage = 0.0;
        // Float samples and the tabulated opacity against double and pow; the
        // isosurface's shading differs by the gradient's estimate.
        EXPECT_LT(max_difference(slow, fast, &coverage), iso ? 2e-2 : 2e-4) << "isosurface " << iso;
        EXPECT_GT(coverage, 20.0);
    }
}

TEST(RectilinearMarcher, LitFramesMatchTheGeneralSamplerWithinTheGradientsDifference) {
    auto grid = blobs(33);
    const Image slow = render(scene(grid, style(true, false), false, false));
    const Image fast = render(scene(grid, style(true, false), true, true));
    // Node central differences, interpolated, against central differences of
    // the interpolated field: both O(h²) estimates of the same gradient.
    EXPECT_LT(max_difference(slow, fast), 2e-2);
}

// A linear field: both paths' gradients are exact (node central differences,
// one-sided at the grid's faces, interpolated; central differences of the
// interpolated field, one-sided at the faces), so lit frames may differ only
// by float rounding, wherever the light is. The general sampler once took a
// neighbour outside the box, clamped onto the face, and shrank the gradient
// across it: 0.03 (0.07 placed) with the camera outside, 6e-4 to 7e-4 inside.
std::shared_ptr<RectilinearGrid> linear(std::size_t n) {
    return cube_grid(n, [](const glm::dvec3& p) { return 0.55 + 0.25 * p.x + 0.15 * p.y - 0.05 * p.z; });
}

TEST(RectilinearMarcher, LitFramesOfALinearFieldMatchTheGeneralSamplerWhereverTheLightIs) {
    auto grid = linear(17);
    struct View {
        glm::dvec3 eye, look_at;
    };
    const View views[] = {{{2.2, 1.4, 3.1}, {0.0, 0.0, 0.0}}, {{0.1, -0.2, 0.3}, {0.8, 0.5, -0.6}}};  // outside, inside
    const Transform turned(glm::dmat4(glm::dvec4(1.2, 0.0, 0.0, 0.0), glm::dvec4(0.0, 0.0, -1.0, 0.0),
                                      glm::dvec4(0.0, 1.1, 0.0, 0.0), glm::dvec4(0.1, 0.0, 0.2, 1.0)));
    for (const bool turn : {false, true})
        for (const View& view : views)
            for (const double side : {1.0, -1.0}) {  // the light travels along the view (from the viewer's side), or against it
                const glm::dvec3 along = side * glm::normalize(view.look_at - view.eye) + glm::dvec3(0.1, -0.15, 0.05);
                Image images[2];
                for (const bool fast : {false, true}) {
                    Scene s = scene(grid, style(true, false), fast, fast, turn ? turned : Transform());
                    s.camera.eye = view.eye;
                    s.camera.look_at = view.look_at;
                    s.lights.front().direction = along;
                    images[fast] = render_frame(s);
                }
                double coverage = 0.0;
                // Float samples and shading against double: a few ulps (2e-7 seen).
                EXPECT_LT(max_difference(images[0], images[1], &coverage), 1e-5)
                    << "eye " << view.eye.x << " light side " << side << " turned " << turn;
                EXPECT_GT(coverage, 20.0);
            }
}

// Lighting changes a sample's colour, never its opacity: a lit frame's alpha
// must be the unlit frame's to the bit, with the same samples interpolated,
// rays that turn opaque included. The lit march shades its samples four at
// once after taking them, so this checks that it rewinds to the sample that
// made a pixel opaque.
TEST(RectilinearMarcher, LightingLeavesOpacityAndEarlyTerminationAlone) {
    auto grid = blobs(41);
    VolumeStyle dense = style(false, false);
    dense.transfer = TransferFunction({{0.0, {0.2, 0.4, 1.0}}, {1.0, {1.0, 0.2, 0.1}}}, {{0.3, 0.0}, {0.5, 1.0}}, 0.05);
    MarchCounts counts[2];
    Image images[2];
    for (const bool lit : {false, true}) {
        dense.shading = lit;
        Scene s = scene(grid, dense, true, true);
        static_cast<RectilinearVolume&>(*s.objects.front()).marcher()->count_into(&counts[lit]);
        images[lit] = render_frame(s);
    }
    int opaque = 0, differing = 0, colour_changed = 0;
    for (int y = 0; y < images[0].height(); ++y)
        for (int x = 0; x < images[0].width(); ++x) {
            differing += images[0].at(x, y).w != images[1].at(x, y).w;
            opaque += images[0].at(x, y).w > 0.98f;
            colour_changed += images[0].at(x, y).x != images[1].at(x, y).x;
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(opaque, 50);           // early termination was exercised
    EXPECT_GT(colour_changed, 100);  // and the lit frame was lit
    EXPECT_EQ(counts[1].interpolated, counts[0].interpolated);
    EXPECT_EQ(counts[1].skipped, counts[0].skipped);
}

TEST(RectilinearMarcher, SkippingChangesNothingAndJumpsSamples) {
    auto grid = blobs(41);
    MarchCounts counts[2];
    Image images[2];
    for (const bool skip : {false, true}) {
        Scene s = scene(grid, style(true, true), true, skip);
        auto& volume = static_cast<RectilinearVolume&>(*s.objects.front());
        ASSERT_NE(volume.marcher(), nullptr);
        volume.marcher()->count_into(&counts[skip]);
        images[skip] = render_frame(s);
    }
    EXPECT_LT(max_difference(images[0], images[1]), 1e-6);
    EXPECT_EQ(counts[0].skipped, 0u);
    EXPECT_GT(counts[1].skipped, counts[1].interpolated / 4);
    EXPECT_LT(counts[1].interpolated, counts[0].interpolated);
}

// Skipping against no skipping from viewpoints that stress the jumps: rays
// that start inside the volume (camera inside, data behind it too), a view
// with all the data behind the camera, and a transfer function whose zero
// range lies inside the field's (visible values below and above it).
TEST(RectilinearMarcher, SkippingChangesNothingFromAnyViewpoint) {
    auto grid = blobs(41);
    struct View {
        glm::dvec3 eye, look_at;
        bool sees_data;
    };
    const View views[] = {{{2.2, 1.4, 3.1}, {0.0, 0.0, 0.0}, true},
                          {{0.1, -0.2, 0.3}, {0.8, 0.5, -0.6}, true},   // inside, blobs ahead and behind
                          {{0.3, -0.2, 0.1}, {-0.4, -0.3, -0.2}, true},  // at a blob's peak: rays start in sight
                          {{2.2, 1.4, 3.1}, {5.0, 3.0, 6.0}, false}};  // the volume behind the camera
    VolumeStyle middle_zero = style(true, true);
    middle_zero.transfer = TransferFunction({{0.0, {0.2, 0.4, 1.0}}, {1.0, {1.0, 0.2, 0.1}}},
                                            {{0.0, 0.4}, {0.08, 0.0}, {0.6, 0.0}, {0.8, 0.7}}, 0.5);
    middle_zero.isosurfaces = {Isosurface{0.7, {0.9, 0.9, 0.9}, 0.4}};
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
        for (const VolumeStyle& look : {style(false, false), style(true, true), middle_zero})
            for (const View& view : views) {
                MarchCounts counts[2];
                Image images[2];
                for (const bool skip : {false, true}) {
                    Scene s = scene(grid, look, true, skip, Transform(), integration);
                    s.camera.eye = view.eye;
                    s.camera.look_at = view.look_at;
                    static_cast<RectilinearVolume&>(*s.objects.front()).marcher()->count_into(&counts[skip]);
                    images[skip] = render_frame(s);
                }
                double coverage = 0.0;
                const std::string what = std::string(integration == Integration::sampled ? "sampled" : "preintegrated") +
                                         " eye " + std::to_string(view.eye.x) + " look " +
                                         std::to_string(view.look_at.x) + " lit " + std::to_string(look.shading);
                EXPECT_LT(max_difference(images[0], images[1], &coverage), 1e-6) << what;
                if (!view.sees_data) {
                    EXPECT_EQ(coverage, 0.0) << what;
                    EXPECT_EQ(counts[1].interpolated + counts[1].skipped, 0u) << what;
                    continue;
                }
                EXPECT_GT(coverage, 5.0) << what;
                EXPECT_EQ(counts[0].skipped, 0u) << what;
                EXPECT_GT(counts[1].skipped, 0u) << what;
            }
}

// The pre-integrated march against the generic pre-integration (which
// subdivides each step until the field is linear along it): the steps'
// curvature, the table's bilinear lookup and the averaged gradient are the
// difference.
TEST(RectilinearMarcher, PreintegratedFramesMatchTheGeneralPreintegration) {
    auto grid = blobs(33);
    const Transform placement = Transform(glm::dmat4(glm::dvec4(1.2, 0.0, 0.0, 0.0), glm::dvec4(0.0, 0.0, -1.0, 0.0),
                                                     glm::dvec4(0.0, 1.1, 0.0, 0.0), glm::dvec4(0.1, 0.0, 0.2, 1.0)));
    for (const bool lit : {false, true})
        for (const bool iso : {false, true}) {
            const VolumeStyle look = style(lit, iso);
            const Image slow = render(scene(grid, look, false, false, placement, Integration::preintegrated));
            Scene fast_scene = scene(grid, look, true, true, placement, Integration::preintegrated);
            MarchCounts counts;
            static_cast<RectilinearVolume&>(*fast_scene.objects.front()).marcher()->count_into(&counts);
            const Image fast = render_frame(fast_scene);
            double coverage = 0.0;
            EXPECT_LT(max_difference(slow, fast, &coverage), lit ? 2e-2 : 3e-3) << "lit " << lit << " iso " << iso;
            EXPECT_GT(coverage, 20.0);
            EXPECT_GT(counts.interpolated, 1000u);  // the marcher did the work
        }
}

TEST(RectilinearMarcher, PreintegratedSkippingChangesNothing) {
    auto grid = blobs(41);
    MarchCounts counts[2];
    Image images[2];
    for (const bool skip : {false, true}) {
        Scene s = scene(grid, style(true, true), true, skip, Transform(), Integration::preintegrated);
        static_cast<RectilinearVolume&>(*s.objects.front()).marcher()->count_into(&counts[skip]);
        images[skip] = render_frame(s);
    }
    EXPECT_LT(max_difference(images[0], images[1]), 1e-5);
    EXPECT_EQ(counts[0].skipped, 0u);
    EXPECT_GT(counts[1].skipped, counts[1].interpolated / 4);
}

TEST(RectilinearMarcher, SkippedBlocksHoldNoValueWithOpacityOrALevel) {
    auto grid = blobs(41);
    const VolumeStyle look = style(false, true);
    const RectilinearMarcher marcher(*grid, grid->field("value"), Transform(), look, true);
    ASSERT_NE(marcher.blocks(), nullptr);
    const ValueRangeBlocks& blocks = *marcher.blocks();
    const double step = 0.02;
    const auto along = blocks.blocks_along();
    const std::size_t per = blocks.cells_per_block();
    const std::size_t cells = grid->dims().nx - 1;
    int skipped = 0, kept = 0;
    for (std::size_t b = 0; b < blocks.block_count(); ++b) {
        if (!marcher.block_skipped(b, step)) {
            ++kept;
            continue;
        }
        ++skipped;
        // The block's nodes, found here from the grid, not from its ranges.
        const std::size_t a[3] = {b % along[0], (b / along[0]) % along[1], b / (along[0] * along[1])};
        float lo = INFINITY, hi = -INFINITY;
        for (std::size_t k = a[2] * per; k <= std::min((a[2] + 1) * per, cells); ++k)
            for (std::size_t j = a[1] * per; j <= std::min((a[1] + 1) * per, cells); ++j)
                for (std::size_t i = a[0] * per; i <= std::min((a[0] + 1) * per, cells); ++i) {
                    const float v = grid->field("value").values[grid->node_index(i, j, k)];
                    lo = std::min(lo, v), hi = std::max(hi, v);
                }
        // Trilinear values in its cells lie in [lo, hi]: none visible, none
        // across the isosurface's level.
        for (int s = 0; s <= 256; ++s)
            ASSERT_EQ(marcher.table(step).at(lo + (hi - lo) * static_cast<float>(s) / 256.0f).alpha, 0.0f) << b;
        EXPECT_FALSE(lo < 0.5f && hi >= 0.5f) << b;
    }
    EXPECT_GT(skipped, 0);
    EXPECT_GT(kept, 0);
}

void expect_generic_crossings(Integration integration) {
    auto grid = blobs(33);
    VolumeStyle look = style(false, true);
    look.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});
    RectilinearVolumeSettings set;
    set.field = "value";
    const RectilinearVolume fast(grid, set, Transform(), look);
    set.fast_march = false;
    const RectilinearVolume slow(grid, set, Transform(), look);
    int found = 0;
    for (int a = 0; a < 30; ++a) {
        Ray ray;
        const double angle = 0.21 * a;
        ray.direction = glm::normalize(glm::dvec3(std::cos(angle), std::sin(angle), 0.4 * std::sin(2.0 * angle)));
        ray.origin = glm::dvec3(0.05 * (a % 5), -0.04 * (a % 3), 0.02) - 3.0 * ray.direction;
        std::vector<double> crossings[2];
        for (const RectilinearVolume* v : {&slow, &fast}) {
            IntersectionList list;
            v->intersect(ray, std::vector<ElementId>{0}, 0, list);
            list.sort();
            ASSERT_EQ(list.size(), 2u);
            const IntegratorSetup setup({v}, integration, {}, SamplePositions{0.0, 0.017});
            RayIntegrator integrator(setup);
            integrator.keep_crossings(true);
            integrator.begin_ray(ray);
            integrator.enter({list.entries()[0].t, 0, 0, 0.0});
            Pixel pixel(2.0);  // never opaque
            integrator.integrate(list.entries()[0].t, list.entries()[1].t, pixel);
            crossings[v == &fast] = integrator.crossings();
        }
        ASSERT_EQ(crossings[0].size(), crossings[1].size()) << a;
        for (std::size_t c = 0; c < crossings[0].size(); ++c) EXPECT_NEAR(crossings[0][c], crossings[1][c], 1e-7);
        found += static_cast<int>(crossings[0].size());
    }
    EXPECT_GT(found, 20);
}

TEST(RectilinearMarcher, CrossingsAreTheGeneralSamplersCrossings) { expect_generic_crossings(Integration::sampled); }

TEST(RectilinearMarcher, PreintegratedCrossingsAreTheGeneralPreintegrationsCrossings) {
    expect_generic_crossings(Integration::preintegrated);
}

TEST(RectilinearMarcher, APointLightLeavesTheStretchToTheIntegrator) {
    auto grid = blobs(9);
    const VolumeStyle look = style(true, false);  // outlives the marcher, which points to it
    const RectilinearMarcher marcher(*grid, grid->field("value"), Transform(), look, false);
    const Light point{Light::Type::point, {}, glm::dvec3(3.0), 1.0, glm::dvec3(1.0)};
    PreviousSample previous;
    Pixel pixel;
    Ray ray;
    ray.origin = {0.0, 0.0, -3.0};
    EXPECT_FALSE(marcher.composite(ray, {2.0, 4.0, 0.0, 0.1, 1e-7}, std::span(&point, 1), previous, pixel, nullptr));
    EXPECT_TRUE(marcher.composite(ray, {2.0, 4.0, 0.0, 0.1, 1e-7}, {}, previous, pixel, nullptr));
}

TEST(RectilinearMarcher, OnlyUniformFullyValidGridsAreMarched) {
    EXPECT_TRUE(RectilinearMarcher::supports(*blobs(5)));
    RectilinearGrid stretched({0.0, 1.0, 3.0}, {0.0, 1.0}, {0.0, 1.0});
    EXPECT_FALSE(RectilinearMarcher::supports(stretched));
    RectilinearGrid holed = RectilinearGrid::uniform({3, 3, 3}, glm::dvec3(0.0), glm::dvec3(1.0));
    holed.set_valid(4, false);
    EXPECT_FALSE(RectilinearMarcher::supports(holed));
    EXPECT_FALSE(RectilinearMarcher::supports(RectilinearGrid::uniform({3, 3, 1}, glm::dvec3(0.0), glm::dvec3(1.0))));
}

}  // namespace
}  // namespace hexray

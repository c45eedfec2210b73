// CurvilinearVolume: cells as 12 triangles, both intersection strategies,
// and the hard cases of R §3.3 — warped cells, rays through edges and
// vertices, collapsed and inverted cells.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include <tbb/global_control.h>

#include "grid/hex_cell.h"
#include "primitives/curvilinear_volume.h"
#include "support/curvilinear_scenes.h"
#include "scanline/frame.h"
#include "scanline/ray_walk.h"

namespace hexray {
namespace {

using namespace test;

double linear(const glm::dvec3& p) { return 0.25 + 0.25 * p.x + 0.125 * p.y + 0.0625 * p.z; }





TEST(CurvilinearVolume, ConstantFieldOnAWarpedBoxGivesTheSamePixelForEveryRay) {
    // A leak between cells (a missed triangle) or a double count shows as a
    // pixel off the Beer–Lambert value (float images: 1e-6; one lost cell of
    // six would be 0.05 off).
    const double sigma = 1.3;
    for (CellStrategy strategy : {CellStrategy::scanline, CellStrategy::walk}) {
        Scene s = orthographic_down_z(24);
        s.objects.push_back(std::make_unique<CurvilinearVolume>(warped_box(7, 0.3, constant), settings(strategy, Interpolation::isoparametric, 0.01),
                                                                constant_style(1.0 - std::exp(-sigma))));
        const Image image = render(s);
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x)
                ASSERT_NEAR(image.at(x, y).w, 1.0 - std::exp(-sigma), 1e-6) << x << "," << y;
    }
}

TEST(CurvilinearVolume, BothStrategiesGiveTheSameImage) {
    Image images[2];
    for (CellStrategy strategy : {CellStrategy::scanline, CellStrategy::walk}) {
        Scene s;
        s.image.width = 40;
        s.image.height = 30;
        s.render.adaptive_tolerance = 0.0;  // every pixel traced: both strategies compared ray by ray
        s.camera.eye = {2.2, 1.6, 2.9};
        s.camera.look_at = {0.5, 0.5, 0.5};
        VolumeStyle style;
        style.transfer = TransferFunction({{0.2, glm::dvec3(0, 0, 1)}, {0.7, glm::dvec3(1, 0, 0)}}, {{0.2, 0.0}, {0.7, 0.9}});
        style.isosurfaces = {Isosurface{0.5, glm::dvec3(1.0), 0.4}};
        style.shading = true;
        s.objects.push_back(std::make_unique<CurvilinearVolume>(warped_box(6, 0.35, linear), settings(strategy), style));
        images[strategy == CellStrategy::walk] = render(s);
    }
    double coverage = 0.0;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            coverage += images[0].at(x, y).w;
            for (int c = 0; c < 4; ++c) ASSERT_NEAR(images[0].at(x, y)[c], images[1].at(x, y)[c], 1e-12) << x << "," << y;
        }
    EXPECT_GT(coverage, 100.0);
}

TEST(CurvilinearVolume, AdaptiveRefinementStaysCloseToEveryPixelTraced) {
    // A smooth field without isosurfaces: by default most pixels are
    // interpolated, and the frame stays within a fraction of a percent of
    // the one that traces them all.
    Image images[2];
    FrameStats stats[2];
    for (int adaptive : {0, 1}) {
        Scene s;
        s.image.width = 64;
        s.image.height = 48;
        s.camera.eye = {2.2, 1.6, 2.9};
        s.camera.look_at = {0.5, 0.5, 0.5};
        if (!adaptive) s.render.adaptive_tolerance = 0.0;
        VolumeStyle style;
        style.transfer = TransferFunction::paper(0.25, 0.7, 0.5);
        s.objects.push_back(
            std::make_unique<CurvilinearVolume>(warped_box(6, 0.35, linear), settings(CellStrategy::walk), style));
        images[adaptive] = render_frame(s, &stats[adaptive]);
    }
    double squared = 0.0, coverage = 0.0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 4; ++c) {
                const double d = images[1].at(x, y)[c] - images[0].at(x, y)[c];
                squared += d * d;
                coverage += c == 3 ? images[0].at(x, y).w : 0.0;
            }
    EXPECT_GT(coverage, 300.0) << "the box fills much of the view";
    EXPECT_LT(std::sqrt(squared / (64.0 * 48.0 * 4.0)), 0.005) << "RMSE, of full scale";
    EXPECT_EQ(stats[0].pixels_traced, 64u * 48u);
    EXPECT_LT(stats[1].pixels_traced, 64u * 48u * 3u / 4u);
}

TEST(CurvilinearVolume, IsosurfacesAndSteepTransferFunctionsAreSharpFeatures) {
    const auto grid = warped_box(4, 0.2, linear);
    const auto sharp = [&](VolumeStyle style) {
        return CurvilinearVolume(grid, settings(CellStrategy::walk), std::move(style)).has_sharp_features();
    };
    VolumeStyle smooth;
    smooth.transfer = TransferFunction::paper(0.25, 0.7);
    EXPECT_FALSE(sharp(smooth)) << "interpolated by adaptive refinement";
    VolumeStyle with_isosurface = smooth;
    with_isosurface.isosurfaces = {Isosurface{0.5, glm::dvec3(1.0), 0.4}};
    EXPECT_TRUE(sharp(with_isosurface));
    VolumeStyle shells;
    shells.transfer = make_shell_transfer({{0.4, 0.01, {1.0, 0.0, 0.0}, 1.0}, {0.6, 0.01, {0.0, 1.0, 0.0}, 1.0}});
    EXPECT_TRUE(sharp(shells)) << "narrow shells draw thin rings";
}

TEST(CurvilinearVolume, AdaptiveFrameIsBitIdenticalForAnyThreadCount) {
    Scene s;
    s.image.width = 61;  // neither a multiple of the block nor of the band
    s.image.height = 45;
    s.camera.eye = {2.2, 1.6, 2.9};
    s.camera.look_at = {0.5, 0.5, 0.5};
    VolumeStyle style;
    style.transfer = TransferFunction::paper(0.25, 0.7, 0.5);
    s.objects.push_back(
        std::make_unique<CurvilinearVolume>(warped_box(6, 0.35, linear), settings(CellStrategy::walk), style));
    ASSERT_GT(s.render.adaptive_tolerance, 0.0) << "the default refines adaptively";
    Image one;
    FrameStats one_stats;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = render_frame(s, &one_stats);
    }
    for (std::size_t threads : {2u, 5u}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        FrameStats stats;
        const Image many = render_frame(s, &stats);
        EXPECT_EQ(std::memcmp(one.data(), many.data(), sizeof(float) * 4 * 61 * 45), 0) << threads << " threads";
        EXPECT_EQ(stats.pixels_traced, one_stats.pixels_traced);
    }
}

TEST(CurvilinearVolume, LinearFieldsAreReproducedInWarpedCells) {
    // Trilinear (physical) and isoparametric are exact for a linear field
    // on parallelepipeds; on warped cells the physical fit is exact for any
    // linear field by construction, isoparametric to the map's accuracy.
    const auto grid = warped_box(5, 0.35, linear);
    for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
        VolumeStyle style;
        style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});
        style.isosurfaces = {Isosurface{0.5, glm::dvec3(1.0), 1.0}};
        CurvilinearVolume v(grid, settings(CellStrategy::scanline, method), style);
        // The isosurface 0.25 + 0.25x + 0.125y + 0.0625z = 0.5 along x at y = z = 0.5.
        Ray ray;
        ray.origin = {-1.0, 0.5, 0.5};
        ray.direction = {1.0, 0.0, 0.0};
        const Camera camera(orthographic_down_z(4).camera, 4, 4);
        v.prepare(camera);
        std::vector<ElementId> all(grid->cell_count());
        for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<ElementId>(c);
        IntersectionList list;
        v.intersect(ray, all, 0, list);
        list.sort();
        std::vector<const Renderable*> objects{&v};
        for (const Integration integration : {Integration::sampled, Integration::preintegrated}) {
            const IntegratorSetup setup({&v}, integration, {}, SamplePositions{0.0, 0.01});
            RayIntegrator integrator(setup);
            Pixel pixel(1.0);
            walk_intersections(ray, list, objects, ShadeContext{{}, SamplePositions{0.0, 0.01}}, integrator, pixel);
            EXPECT_NEAR(pixel.alpha(), 1.0, 1e-12) << to_string(method);  // the isosurface was found
        }
        if (method == Interpolation::trilinear) {
            EXPECT_EQ(v.counters().singular_fits.load(), 0u);
        }
    }
}

TEST(CurvilinearVolume, BlankedCellsAreHoles) {
    auto grid = warped_box(3, 0.0, constant);
    std::vector<std::int32_t> iblank(grid->node_count(), 1);
    iblank[grid->node_index(2, 2, 2)] = 0;  // the far corner: cell (1, 1, 1) becomes a hole
    auto blanked = std::make_shared<CurvilinearGrid>(grid->dims(), grid->points());
    blanked->add_field("value", std::vector<float>(grid->node_count(), 0.5f));
    blanked->set_iblank(iblank);
    const double sigma = 1.0;
    Scene s = orthographic_down_z(4, 1.0);
    s.objects.push_back(std::make_unique<CurvilinearVolume>(blanked, settings(CellStrategy::walk, Interpolation::isoparametric, 0.01),
                                                            constant_style(1.0 - std::exp(-sigma))));
    const Image image = render(s);
    // Pixel (3, 0) looks down the column x, y ∈ [0.5, 1]: half of it is the hole.
    EXPECT_NEAR(image.at(3, 0).w, 1.0 - std::exp(-0.5 * sigma), 1e-6);
    EXPECT_NEAR(image.at(0, 3).w, 1.0 - std::exp(-sigma), 1e-6);
}

// Two blocks of one grid, stacked: A over z ∈ [0, 1], B over [1, 2], the
// field z, an isosurface at 1 — exactly on the blocks' shared face. Seen
// from above, every ray crosses it once (opacity ½ shows whether once or
// twice). Per-object state (two groups) loses it when sampled: B's values
// all lie at or above the level, A's all below.
double height(const glm::dvec3& p) { return p.z; }

double alpha_through_two_blocks(bool one_group, Integration integration) {
    const auto lower = warped_box(4, 0.0, height);
    std::vector<glm::dvec3> raised;
    for (const auto& p : lower->points()) raised.push_back(p + glm::dvec3(0.0, 0.0, 1.0));
    auto upper = std::make_shared<CurvilinearGrid>(lower->dims(), raised);
    std::vector<float> values;
    for (const auto& p : raised) values.push_back(static_cast<float>(p.z));
    upper->add_field("value", std::move(values));
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});
    style.isosurfaces = {Isosurface{1.0, glm::dvec3(1.0), 0.5}};
    Scene s = orthographic_down_z(4);
    s.render.integration = integration;
    s.camera.eye = {0.5, 0.5, 5.0};
    auto a = std::make_unique<CurvilinearVolume>(lower, settings(CellStrategy::walk, Interpolation::isoparametric, 0.03), style);
    auto b = std::make_unique<CurvilinearVolume>(upper, settings(CellStrategy::walk, Interpolation::isoparametric, 0.03), style);
    if (one_group) b->set_volume_group(a->volume_group());
    s.objects.push_back(std::move(a));
    s.objects.push_back(std::move(b));
    const Image image = render(s);
    double lo = 1.0, hi = 0.0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            lo = std::min(lo, static_cast<double>(image.at(x, y).w));
            hi = std::max(hi, static_cast<double>(image.at(x, y).w));
        }
    EXPECT_EQ(lo, hi) << "every ray alike";
    return hi;
}

TEST(CurvilinearVolume, AnIsosurfaceOnTheFaceBetweenTwoBlocksOfOneGridIsFoundOnce) {
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
        EXPECT_NEAR(alpha_through_two_blocks(true, integration), 0.5, 1e-6) << (integration == Integration::sampled);
    EXPECT_NEAR(alpha_through_two_blocks(false, Integration::sampled), 0.0, 1e-6) << "the state kept per object";
}

double curved(const glm::dvec3& p) { return 0.3 + p.x * p.y + 0.5 * p.z * p.z; }

// A stretch of ray inside one cell, from local coordinates a to b.
struct CellChord {
    std::uint32_t cell;
    Ray ray;  // ray.at(0) and ray.at(1) are the ends
};

CellChord cell_chord(const CurvilinearGrid& grid, CellIndex index, const glm::dvec3& a, const glm::dvec3& b) {
    const auto nodes = cell_corner_nodes(grid, index);
    CellCorners corners;
    for (std::size_t c = 0; c < 8; ++c) corners[c] = grid.point(nodes[c]);
    const TrilinearMap map(corners);
    const GridDims d = grid.dims();
    CellChord chord{static_cast<std::uint32_t>(index.i + (d.nx - 1) * (index.j + (d.ny - 1) * index.k)), Ray{}};
    chord.ray.origin = map(a);
    chord.ray.direction = map(b) - map(a);
    return chord;
}

TEST(CurvilinearVolume, CubicsAlongACellEqualTheInterpolantWhereTheyAreGiven) {
    const glm::dvec3 a(0.1, 0.3, 0.2), b(0.9, 0.6, 0.8);
    for (const double amplitude : {0.0, 0.35}) {
        const auto grid = warped_box(5, amplitude, curved);
        for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
            CurvilinearVolume v(grid, settings(CellStrategy::walk, method), constant_style(0.5));
            int given = 0;
            for (std::size_t c = 0; c < 27; ++c) {
                const CellChord chord = cell_chord(*grid, {c % 3 + 1, c / 3 % 3, c / 9}, a, b);
                VolumeRayState state;
                SegmentCubic opacity, color;
                // A loose tolerance on warped cells: the cubic stands within it.
                const double tolerance = amplitude == 0.0 ? 1e-12 : 1e-3;
                if (!v.cubics_along(chord.ray, chord.cell, 0.0, 1.0, tolerance, state, opacity, color)) continue;
                ++given;
                for (double x : {0.0, 0.2, 0.5, 0.9, 1.0}) {
                    const double want = *v.value_at(chord.ray.at(x), chord.cell, FieldRole::opacity, nullptr);
                    // Trilinear and affine cells: exact; warped isoparametric: the first-order estimate, 3× margin.
                    const double allowed = method == Interpolation::trilinear || amplitude == 0.0 ? 1e-12 : 3.0 * tolerance;
                    EXPECT_NEAR(opacity(x), want, allowed) << to_string(method) << " " << amplitude << " " << c;
                    // The ends are Newton's (to 1e-10 of the cell's size), even
                    // where the chord between them is only near the ray: exact.
                    if (x == 0.0 || x == 1.0) {
                        EXPECT_NEAR(opacity(x), want, 1e-6) << to_string(method) << " " << c;
                    }
                    EXPECT_EQ(color(x), opacity(x));  // no colour field: the same cubic
                }
                // The ray's hint is left at the stretch's back.
                EXPECT_EQ(state.hint_element, method == Interpolation::isoparametric ? chord.cell : ~0u);
            }
            // Affine cells and the physical fit always have one; strongly warped isoparametric cells some (10 of 27).
            if (method == Interpolation::trilinear || amplitude == 0.0) EXPECT_EQ(given, 27) << to_string(method);
            else EXPECT_GE(given, 5);
        }
    }
}

// The integrator's one-cell path (a lone unlit cell: RayIntegrator::
// integrate_one_cell) against its general path, ray by ray, bit for bit:
// warped cells with and without cubics, an isosurface, a colour field, a
// camera outside and one inside the grid (rays that start in a cell).
TEST(CurvilinearVolume, TheOneCellPathGivesTheGeneralPathsPixelsBitForBit) {
    auto grid = warped_box(6, 0.35, curved);
    std::vector<float> colours;
    for (const auto& p : grid->points()) colours.push_back(static_cast<float>(0.2 + 0.6 * p.y));
    grid->add_field("colour", std::move(colours));
    struct Case {
        glm::dvec3 eye;
        bool isosurface, colour_field;
    };
    for (const Case& c : {Case{{2.2, 1.7, 2.9}, false, false}, Case{{2.2, 1.7, 2.9}, true, false},
                          Case{{2.2, 1.7, 2.9}, false, true}, Case{{0.45, 0.52, 0.48}, false, false}}) {
        VolumeStyle style;
        style.transfer = TransferFunction({{0.3, glm::dvec3(0.0, 1.0, 0.0)}, {0.8, glm::dvec3(0.0, 0.0, 1.0)},
                                           {1.3, glm::dvec3(1.0, 0.0, 0.0)}},
                                          {{0.3, 0.0}, {1.3, 1.0}});
        if (c.isosurface) style.isosurfaces = {Isosurface{0.7, glm::dvec3(1.0, 1.0, 0.0), 0.4}};
        CurvilinearVolumeSettings s = settings(CellStrategy::walk, Interpolation::isoparametric);
        if (c.colour_field) s.color_field = "colour";
        CurvilinearVolume v(grid, s, style);
        CameraSettings cs;
        cs.eye = c.eye;
        cs.look_at = {0.5, 0.5, 0.5};
        cs.fov_degrees = c.eye.x > 1.0 ? 32.0 : 70.0;  // outside: the box fills most of the view
        const int size = 24;
        const Camera camera(cs, size, size);
        const auto footprints = v.prepare(camera);
        std::vector<ElementId> all(footprints.size());
        for (std::size_t e = 0; e < all.size(); ++e) all[e] = static_cast<ElementId>(e);
        std::vector<const Renderable*> objects{&v};
        const IntegratorSetup setup({&v}, Integration::preintegrated, {}, SamplePositions{});
        RayIntegrator fast(setup), general(setup);
        general.allow_one_cell_path(false);
        int seen = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const Ray ray = camera.ray_through(x + 0.5, y + 0.5);
                IntersectionList list;
                v.intersect(ray, all, 0, list);
                list.sort();
                Pixel a(1.0), b(1.0);
                walk_intersections(ray, list, objects, ShadeContext{{}, SamplePositions{}}, fast, a);
                walk_intersections(ray, list, objects, ShadeContext{{}, SamplePositions{}}, general, b);
                ASSERT_EQ(a.alpha(), b.alpha()) << x << " " << y;
                ASSERT_EQ(a.color(), b.color()) << x << " " << y;
                seen += a.alpha() > 0.05;
            }
        EXPECT_GT(seen, size * size / 4) << "most rays see the volume";
    }
}

TEST(CurvilinearVolume, NoCubicWhereTheCellIsTooFarFromAffineForTheTolerance) {
    const auto grid = warped_box(5, 0.35, curved);
    CurvilinearVolume v(grid, settings(CellStrategy::walk, Interpolation::isoparametric), constant_style(0.5));
    const CellChord chord = cell_chord(*grid, {1, 1, 1}, {0.0, 0.1, 0.2}, {1.0, 0.9, 0.7});
    VolumeRayState state;
    SegmentCubic opacity, color;
    EXPECT_FALSE(v.cubics_along(chord.ray, chord.cell, 0.0, 1.0, 1e-9, state, opacity, color));
    EXPECT_TRUE(v.cubics_along(chord.ray, chord.cell, 0.0, 1.0, 1.0, state, opacity, color));
}

}  // namespace
}  // namespace hexray

// OctreeVolume (R §6): leaves as rectilinear cells stepped at their own
// size, empty and invisible leaves skipped; a linear field renders as the
// curvilinear volume does; `original` sampling takes the grid's values.

#include <gtest/gtest.h>

#include <cmath>

#include "grid/curvilinear_generators.h"
#include "primitives/octree_volume.h"
#include "resample/octree_build.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

using namespace test;

double linear(const glm::dvec3& p) { return 0.25 + 0.25 * p.x + 0.125 * p.y + 0.0625 * p.z; }

struct Built {
    std::shared_ptr<CurvilinearGrid> grid;
    std::shared_ptr<const CurvilinearSampler> sampler;
    std::shared_ptr<const Octree> tree;
};

Built octree_of(std::shared_ptr<CurvilinearGrid> grid, std::size_t max_samples) {
    Built b{std::move(grid), nullptr, nullptr};
    b.sampler = std::make_shared<const CurvilinearSampler>(std::vector<CurvilinearBlock>{{b.grid.get(), std::nullopt}},
                                                           "value", Interpolation::isoparametric);
    const CurvilinearGrid* blocks[] = {b.grid.get()};
    b.tree = std::make_shared<const Octree>(build_octree(blocks, *b.sampler, max_samples));
    return b;
}

VolumeStyle ramp_style() {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.25, glm::dvec3(0, 0, 1)}, {0.7, glm::dvec3(1, 0, 0)}}, {{0.25, 0.1}, {0.7, 0.9}});
    return style;
}

Scene oblique_view(int size) {
    Scene s;
    s.image.width = s.image.height = size;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced
    s.render.opacity_threshold = 1.0;
    s.camera.eye = {2.2, 1.6, 2.9};
    s.camera.look_at = {0.5, 0.5, 0.5};
    return s;
}

struct ImageDifference {
    double rmse = 0.0, max = 0.0;
};

ImageDifference difference(const Image& a, const Image& b) {
    ImageDifference d;
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < 4; ++c) {
                const double e = std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
                sum += e * e;
                d.max = std::max(d.max, e);
            }
    d.rmse = std::sqrt(sum / (4.0 * a.width() * a.height()));
    return d;
}

Image render_curvilinear(std::shared_ptr<CurvilinearGrid> grid, double step, Integration integration) {
    Scene s = oblique_view(40);
    VolumeStyle style = ramp_style();
    style.integration = integration;
    s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, settings(CellStrategy::walk, Interpolation::isoparametric, step), style));
    return render(s);
}

Image render_octree(const Built& b, OctreeVolumeSettings settings, Integration integration) {
    Scene s = oblique_view(40);
    VolumeStyle style = ramp_style();
    style.integration = integration;
    s.objects.push_back(std::make_unique<OctreeVolume>(b.tree, b.sampler, settings, style));
    return render(s);
}

TEST(OctreeVolume, LinearFieldAtTheSameStepRendersAsTheCurvilinearVolume) {
    // Isoparametric interpolation reproduces a linear field, and so does a
    // leaf's trilinear interpolant: at one shared step both sample the same
    // field at the same depths. Pre-integrated, the images differ by
    // rounding only (float pixels: under 1e-5 of full scale); sampled, each
    // sample's length is cut where its span ends, leaves' faces against
    // cells' faces, which moves weight between neighbouring samples
    // (measured: 4.0e-5; bound 1e-4).
    const auto grid = warped_box(6, 0.3, linear);
    const Built b = octree_of(grid, 8);
    ASSERT_GT(b.tree->leaves.size(), 8u);
    for (Integration integration : {Integration::sampled, Integration::preintegrated}) {
        const double step = 0.005;  // finer than every leaf's own (half its edge)
        const Image direct = render_curvilinear(grid, step, integration);
        const Image octree = render_octree(b, {OctreeSampling::leaf, step}, integration);
        const ImageDifference d = difference(direct, octree);
        EXPECT_LT(d.max, integration == Integration::sampled ? 1e-4 : 1e-5) << static_cast<int>(integration);
        double alpha = 0.0;
        for (int y = 0; y < 40; ++y) alpha = std::max(alpha, double(octree.at(20, y).w));
        EXPECT_GT(alpha, 0.3);  // something was drawn
    }
}

TEST(OctreeVolume, LinearFieldAtTheLeavesOwnStepsStaysCloseToTheCurvilinearVolume) {
    // Each leaf at half its shortest edge (here 0.1 to 0.2), against the
    // curvilinear volume at each cell's own step (half its mean edge, about
    // 0.1): the field is the same, only the sample positions and steps
    // differ. Measured (sampled, 40², RGBA of full scale): RMSE 0.0024, max
    // 0.022; the bounds leave room for other compilers' rounding only.
    const auto grid = warped_box(6, 0.3, linear);
    const Built b = octree_of(grid, 8);
    const Image direct = render_curvilinear(grid, 0.0, Integration::sampled);
    const Image octree = render_octree(b, {OctreeSampling::leaf, 0.0}, Integration::sampled);
    const ImageDifference d = difference(direct, octree);
    RecordProperty("rmse", std::to_string(d.rmse));
    EXPECT_LT(d.rmse, 3e-3) << d.max;
    EXPECT_LT(d.max, 3e-2);
}

double curved(const glm::dvec3& p) { return 0.25 + 0.45 * p.x * p.x * p.y + 0.2 * p.z * p.z; }

TEST(OctreeVolume, OriginalSamplingTakesTheCurvilinearValues) {
    // A field trilinear interpolation does not reproduce: at points along a
    // ray, original sampling gives the curvilinear sampler's values (to
    // Newton's tolerance: the inversion starts from another hint), leaf
    // sampling does not.
    const auto grid = warped_box(6, 0.3, curved);
    const Built b = octree_of(grid, 64);  // coarse leaves
    const OctreeVolume original(b.tree, b.sampler, {OctreeSampling::original, 0.0}, ramp_style());
    const OctreeVolume leaf(b.tree, b.sampler, {OctreeSampling::leaf, 0.0}, ramp_style());
    Ray ray;
    ray.origin = {-0.3, 0.2, -0.4};
    ray.direction = glm::normalize(glm::dvec3(1.0, 0.55, 1.1));
    IntersectionList list;
    original.intersect(ray, {}, 0, list);
    ASSERT_FALSE(list.entries().empty());
    double leaf_error = 0.0;
    int points = 0;
    for (const Intersection& e : list.entries()) {
        if (e.kind != IntersectionKind::volume_entry) continue;
        const glm::dvec3 p = ray.at(e.t + 1e-3);
        VolumeRayState state;
        LocatorHint fresh;
        const auto expected = b.sampler->value(p, fresh);
        ASSERT_TRUE(expected.has_value());
        const auto got = original.value_at(p, e.element, FieldRole::opacity, &state);
        ASSERT_TRUE(got.has_value());
        EXPECT_NEAR(*got, *expected, 1e-9);
        leaf_error = std::max(leaf_error, std::abs(*leaf.value_at(p, e.element, FieldRole::opacity, nullptr) - *expected));
        ++points;
    }
    EXPECT_GT(points, 1);
    EXPECT_GT(leaf_error, 1e-3);

    // Rendered at one step, original sampling matches the curvilinear
    // volume up to where the sampled integration cuts its spans (leaves'
    // faces against cells'): measured max 1.2e-4 of full scale.
    const double step = 0.005;
    const Image direct = render_curvilinear(grid, step, Integration::sampled);
    const Image image = render_octree(b, {OctreeSampling::original, step}, Integration::sampled);
    const Image leaf_image = render_octree(b, {OctreeSampling::leaf, step}, Integration::sampled);
    const double original_max = difference(direct, image).max;
    EXPECT_LT(original_max, 5e-4);
    EXPECT_GT(difference(direct, leaf_image).max, 4.0 * original_max);
}

Octree two_leaves_one_empty() {
    // The root split once; the leaves with x < 0.5 hold 0.5 everywhere, the others are empty.
    const std::vector<OctreeSample> samples{{{0.1, 0.1, 0.1}, {}}, {{0.9, 0.9, 0.9}, {}}};
    Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), 1);
    for (OctreeLeaf& leaf : tree.leaves)
        if (tree.nodes[leaf.node].lo.x < 0.5) leaf.corners.fill(0.5);
    return tree;
}

TEST(OctreeVolume, EmptyLeavesAreTransparentAndGetNoSpan) {
    const auto tree = std::make_shared<const Octree>(two_leaves_one_empty());
    const double sigma = 1.3;
    OctreeVolume volume(tree, nullptr, {OctreeSampling::leaf, 0.01}, constant_style(1.0 - std::exp(-sigma)));
    for (std::uint32_t l = 0; l < tree->leaves.size(); ++l)
        EXPECT_EQ(volume.leaf_drawn(l), tree->nodes[tree->leaves[l].node].lo.x < 0.5) << l;

    Scene s = orthographic_down_z(20, 1.0);
    s.objects.push_back(std::make_unique<OctreeVolume>(tree, nullptr, OctreeVolumeSettings{OctreeSampling::leaf, 0.01},
                                                       constant_style(1.0 - std::exp(-sigma))));
    const Image image = render(s);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            // Down z through one unit of 0.5: Beer–Lambert over the whole depth.
            const double expected = x < 10 ? 1.0 - std::exp(-sigma) : 0.0;
            ASSERT_NEAR(image.at(x, y).w, expected, 1e-6) << x << "," << y;
        }
}

TEST(OctreeVolume, InvisibleLeavesGetNoSpanUnlessAnIsosurfaceCrossesThem) {
    auto tree = std::make_shared<Octree>(two_leaves_one_empty());
    for (OctreeLeaf& leaf : tree->leaves) leaf.corners = {0, 1, 0, 1, 0, 1, 0, 1};  // 0 to 1 along x in each leaf
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}, {1.5, 0.0}, {2.0, 1.0}});
    const OctreeVolume hidden(tree, nullptr, {}, style);
    for (std::uint32_t l = 0; l < tree->leaves.size(); ++l) EXPECT_FALSE(hidden.leaf_drawn(l));
    style.isosurfaces = {Isosurface{0.5, glm::dvec3(1.0), 0.5}};
    const OctreeVolume crossed(tree, nullptr, {}, style);
    for (std::uint32_t l = 0; l < tree->leaves.size(); ++l) EXPECT_TRUE(crossed.leaf_drawn(l));
}

TEST(OctreeVolume, LeafStepFollowsTheLeafBoundedByStep) {
    const auto tree = std::make_shared<const Octree>(two_leaves_one_empty());  // leaves of edge 0.5
    const OctreeVolume own(tree, nullptr, {OctreeSampling::leaf, 0.0}, constant_style(0.5));
    EXPECT_DOUBLE_EQ(own.leaf_step(0), 0.25);
    const OctreeVolume bounded(tree, nullptr, {OctreeSampling::leaf, 0.1}, constant_style(0.5));
    EXPECT_DOUBLE_EQ(bounded.leaf_step(0), 0.1);
}

TEST(OctreeVolume, SpansOfNeighbouringLeavesMeetAtTheSameDepth) {
    const auto grid = warped_box(6, 0.3, linear);
    const Built b = octree_of(grid, 2);
    const OctreeVolume volume(b.tree, nullptr, {}, ramp_style());
    Ray ray;
    ray.origin = {-0.3, 0.2, -0.4};
    ray.direction = glm::normalize(glm::dvec3(1.0, 0.55, 1.1));
    IntersectionList list;
    volume.intersect(ray, {}, 0, list);
    list.sort();
    ASSERT_GT(list.size(), 6u);
    // Exit, entry, exit, entry...: each exit's depth is exactly the next entry's.
    const auto& e = list.entries();
    EXPECT_EQ(e.front().kind, IntersectionKind::volume_entry);
    for (std::size_t i = 1; i + 1 < e.size(); i += 2) {
        EXPECT_EQ(e[i].kind, IntersectionKind::volume_exit);
        EXPECT_EQ(e[i + 1].kind, IntersectionKind::volume_entry);
        EXPECT_EQ(e[i].t, e[i + 1].t) << i;
    }
}


TEST(OctreeVolume, LeavesAcrossTheGridsBoundaryTakeTheGridsValues) {
    // The O-grid's wall is a circle: leaves straddling it have corners inside
    // the cylinder (empty). R's rule left them empty, a gap up to a leaf
    // wide along the wall (scenes/octree.toml showed dark bands there); with
    // the sampler they take the grid's values, and where it has none (inside
    // the cylinder) they stay transparent.
    auto grid = std::make_shared<CurvilinearGrid>(make_curvilinear({"o_grid_cylinder", GridDims{32, 12, 4}}).grid);
    const Built b = octree_of(grid, 8);
    const OctreeVolume with(b.tree, b.sampler, {}, ramp_style());
    const OctreeVolume without(b.tree, nullptr, {}, ramp_style());
    const OctreeVolume empty(b.tree, b.sampler, {OctreeSampling::leaf, 0.0, OctreeBoundary::empty}, ramp_style());
    std::size_t straddling = 0;
    for (std::uint32_t l = 0; l < b.tree->leaves.size(); ++l) {
        const OctreeLeaf& leaf = b.tree->leaves[l];
        if (leaf.is_complete() || leaf.is_empty()) continue;
        ++straddling;
        EXPECT_TRUE(with.leaf_from_grid(l));
        EXPECT_FALSE(without.leaf_drawn(l));
        EXPECT_FALSE(empty.leaf_drawn(l));
        const OctreeNode& node = b.tree->nodes[leaf.node];
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p((c & 1) ? node.hi.x : node.lo.x, (c & 2) ? node.hi.y : node.lo.y,
                               (c & 4) ? node.hi.z : node.lo.z);
            const glm::dvec3 q = 0.999 * p + 0.001 * 0.5 * (node.lo + node.hi);  // just inside the leaf
            LocatorHint fresh;
            const auto expected = b.sampler->value(q, fresh);
            const auto got = with.value_at(q, l, FieldRole::opacity, nullptr);
            ASSERT_EQ(got.has_value(), expected.has_value());
            if (got) {
                EXPECT_NEAR(*got, *expected, 1e-9);
            }
        }
    }
    EXPECT_GT(straddling, 10u);
}

}  // namespace
}  // namespace hexray

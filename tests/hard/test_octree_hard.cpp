// Hard cases for R §6's octree: coincident samples, which would split a node
// for ever, and a camera inside the octree, whose rays start in a leaf.

#include <gtest/gtest.h>

#include <cmath>

#include "grid/curvilinear_generators.h"
#include "primitives/octree_volume.h"
#include "resample/octree_build.h"
#include "scanline/frame.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

TEST(OctreeHard, CoincidentSamplesStopAtTheMaximumDepth) {
    // 50 copies of one point (a collapsed cell's nodes): no split separates
    // them, so only kMaxOctreeDepth ends the splitting, with all 50 in one leaf.
    const std::vector<OctreeSample> samples(50, OctreeSample{{0.3, 0.7, 0.1}, {}});
    const Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), 4);
    EXPECT_EQ(tree.depth, kMaxOctreeDepth);
    EXPECT_EQ(tree.nodes.size(), 1u + 8u * kMaxOctreeDepth);
    std::uint32_t most = 0;
    for (const OctreeLeaf& leaf : tree.leaves) most = std::max(most, leaf.samples);
    EXPECT_EQ(most, 50u);
}

TEST(OctreeHard, CollapsedPolesOfTheSphericalShellsBuildAndRender) {
    // spherical_shells repeats each pole's node along a whole row (cells of
    // zero edge length there): coincident samples in a real grid.
    auto grid = std::make_shared<CurvilinearGrid>(make_curvilinear({"spherical_shells", GridDims{9, 12, 4}}).grid);
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", Interpolation::isoparametric);
    const CurvilinearGrid* blocks[] = {grid.get()};
    const auto tree = std::make_shared<const Octree>(build_octree(blocks, sampler, 4));
    EXPECT_EQ(tree->depth, kMaxOctreeDepth);
    EXPECT_LE(tree->nodes.size(), max_octree_nodes(tree->sample_count, 4));
}

TEST(OctreeHard, ACameraInsideTheOctreeSeesTheLeavesAroundIt) {
    // A constant field of opacity per unit length sigma over [-1, 1]³ (the
    // warped box's faces are planar): from an eye inside, each ray's alpha is
    // 1 − exp(−sigma · its length to the box's face).
    auto grid = std::make_shared<CurvilinearGrid>(make_curvilinear({"warped_box", GridDims{7, 7, 7}}).grid);
    grid->add_field("constant", std::vector<float>(grid->node_count(), 0.5f));
    const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "constant", Interpolation::isoparametric);
    const CurvilinearGrid* blocks[] = {grid.get()};
    const auto tree = std::make_shared<const Octree>(build_octree(blocks, sampler, 8));
    const double sigma = 0.7;
    Scene s;
    s.image.width = s.image.height = 16;
    s.render.adaptive_tolerance = 0.0;
    s.render.opacity_threshold = 1.0;
    s.camera.eye = {0.13, -0.21, 0.37};
    s.camera.look_at = s.camera.eye + glm::dvec3(1.0, 0.3, -0.2);
    s.camera.up = {0.0, 0.0, 1.0};
    s.camera.fov_degrees = 70.0;
    s.objects.push_back(std::make_unique<OctreeVolume>(tree, nullptr, OctreeVolumeSettings{OctreeSampling::leaf, 0.02},
                                                       test::constant_style(1.0 - std::exp(-sigma))));
    const Image image = render_frame(s);
    const Camera camera(s.camera, s.image.width, s.image.height);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const Ray ray = camera.ray_through(x + 0.5, y + 0.5);
            double exit = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a)
                if (ray.direction[a] != 0.0)
                    exit = std::min(exit, ((ray.direction[a] > 0 ? 1.0 : -1.0) - ray.origin[a]) / ray.direction[a]);
            const double length = exit * glm::length(ray.direction);
            ASSERT_NEAR(image.at(x, y).w, 1.0 - std::exp(-sigma * length), 1e-5) << x << "," << y;
        }
}

}  // namespace
}  // namespace hexray

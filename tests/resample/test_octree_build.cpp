// resample/octree_build.h: R §6's octree — samples inserted one by one, a
// node split into eight exactly when it holds more than max_samples, corner
// values from the curvilinear sampler.

#include <gtest/gtest.h>

#include <cmath>

#include "grid/curvilinear_generators.h"
#include "resample/octree_build.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

std::vector<OctreeSample> at(std::initializer_list<glm::dvec3> points) {
    std::vector<OctreeSample> out;
    for (const auto& p : points) out.push_back({p, {}});
    return out;
}

// One sample near the centre of each octant of [0, 1]³, then more.
std::vector<OctreeSample> one_per_octant(std::size_t count) {
    std::vector<OctreeSample> out;
    for (std::size_t s = 0; s < count; ++s) {
        const std::size_t c = s % 8;
        const double shift = 0.01 * static_cast<double>(s / 8);
        out.push_back({glm::dvec3((c & 1) ? 0.75 : 0.25, (c & 2) ? 0.75 : 0.25, (c & 4) ? 0.75 : 0.25) + shift, {}});
    }
    return out;
}

TEST(OctreeBuild, MaxSamplesDoNotSplitOneMoreDoes) {
    for (std::size_t max_samples : {1u, 4u, 8u}) {
        const auto full = one_per_octant(max_samples);
        const Octree kept = insert_octree_samples(full, glm::dvec3(0.0), glm::dvec3(1.0), max_samples);
        EXPECT_EQ(kept.nodes.size(), 1u) << max_samples;
        ASSERT_EQ(kept.leaves.size(), 1u);
        EXPECT_EQ(kept.leaves[0].samples, max_samples);
        EXPECT_EQ(kept.depth, 0);

        const auto over = one_per_octant(max_samples + 1);
        const Octree split = insert_octree_samples(over, glm::dvec3(0.0), glm::dvec3(1.0), max_samples);
        EXPECT_EQ(split.nodes.size(), 9u) << max_samples;  // no child holds more than max_samples
        EXPECT_EQ(split.leaves.size(), 8u);
        EXPECT_EQ(split.depth, 1);
        std::uint32_t total = 0;
        for (const OctreeLeaf& leaf : split.leaves) total += leaf.samples;
        EXPECT_EQ(total, max_samples + 1);
    }
}

TEST(OctreeBuild, AChildThatStillHoldsTooManySplitsAgain) {
    // max_samples 2, three samples in the lowest octant: the root splits,
    // its child [0, 0.5]³ still holds 3 and splits; its child [0, 0.25]³
    // holds 2 and stays a leaf.
    const auto samples = at({{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}});
    const Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), 2);
    EXPECT_EQ(tree.nodes.size(), 17u);
    EXPECT_EQ(tree.leaves.size(), 15u);
    EXPECT_EQ(tree.depth, 2);
    const OctreeNode& lowest = tree.nodes[tree.nodes[tree.nodes[0].first_child].first_child];
    ASSERT_TRUE(lowest.is_leaf());
    EXPECT_EQ(lowest.hi, glm::dvec3(0.25));
    EXPECT_EQ(tree.leaves[lowest.leaf].samples, 2u);
    const OctreeNode& upper = tree.nodes[tree.nodes[tree.nodes[0].first_child].first_child + 7];
    EXPECT_EQ(upper.lo, glm::dvec3(0.25));
    EXPECT_EQ(tree.leaves[upper.leaf].samples, 1u);
}

TEST(OctreeBuild, ASampleOnASplittingPlaneGoesToTheUpperSide) {
    const auto samples = at({{0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}});
    const Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), 1);
    const OctreeNode& upper = tree.nodes[tree.nodes[0].first_child + 7];
    ASSERT_TRUE(upper.is_leaf());
    EXPECT_EQ(tree.leaves[upper.leaf].samples, 1u);
    EXPECT_EQ(tree.leaves[tree.nodes[tree.nodes[0].first_child].leaf].samples, 1u);
}

TEST(OctreeBuild, LeavesHoldTheCellOfTheirFirstSampleElseTheirAncestors) {
    std::vector<OctreeSample> samples = at({{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}});
    samples[0].cell = {0, 17};
    samples[1].cell = {0, 23};
    const Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), 1);
    for (const OctreeLeaf& leaf : tree.leaves) {
        if (leaf.samples == 1) {
            const bool second = tree.nodes[leaf.node].lo.x >= 0.125;
            EXPECT_EQ(leaf.hint.cell, second ? 23u : 17u);
        } else {
            EXPECT_EQ(leaf.hint.cell, 17u);  // the first sample of the root, or of the first split child
        }
    }
}

TEST(OctreeBuild, NodeCountStaysUnderItsBound) {
    const auto samples = one_per_octant(1000);
    for (std::size_t m : {1u, 3u, 8u, 64u}) {
        const Octree tree = insert_octree_samples(samples, glm::dvec3(0.0), glm::dvec3(1.0), m);
        EXPECT_LE(tree.nodes.size(), max_octree_nodes(samples.size(), m)) << m;
        for (const OctreeLeaf& leaf : tree.leaves)
            if (tree.nodes[leaf.node].depth < kMaxOctreeDepth) {
                EXPECT_LE(leaf.samples, m);
            }
    }
}

double smooth(const glm::dvec3& p) { return std::sin(3.0 * p.x) * std::cos(2.0 * p.y) + p.z * p.z; }

TEST(OctreeBuild, CornerValuesAreTheCurvilinearSamplersAndEmptyOutsideTheGrid) {
    // R's physical trilinear fit needs no iteration: the same number bit for
    // bit. Isoparametric values depend on where Newton's method started (the
    // walk's hint): equal to its tolerance.
    const auto grid = test::warped_box(7, 0.3, smooth);
    const CurvilinearGrid* blocks[] = {grid.get()};
    for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
        const CurvilinearSampler sampler({{grid.get(), std::nullopt}}, "value", method);
        const Octree tree = build_octree(blocks, sampler, 4);
        ASSERT_GT(tree.leaves.size(), 8u);
        EXPECT_EQ(tree.sample_count, 343u);
        for (const OctreeLeaf& leaf : tree.leaves)
            for (int c = 0; c < 8; ++c) {
                const OctreeNode& node = tree.nodes[leaf.node];
                const glm::dvec3 p((c & 1) ? node.hi.x : node.lo.x, (c & 2) ? node.hi.y : node.lo.y,
                                   (c & 4) ? node.hi.z : node.lo.z);
                LocatorHint fresh;
                const auto expected = sampler.value(p, fresh);
                ASSERT_TRUE(expected.has_value());  // the box's faces are planar: every corner is inside
                const double tolerance = method == Interpolation::trilinear ? 0.0 : 1e-9;
                EXPECT_NEAR(leaf.corners[c], *expected, tolerance);
            }
    }

    // The O-grid's cylinder has no cells: corners inside it are empty.
    const CurvilinearGrid ogrid = make_curvilinear(CurvilinearRequest{"o_grid_cylinder", GridDims{24, 12, 4}}).grid;
    const CurvilinearGrid* oblocks[] = {&ogrid};
    const CurvilinearSampler osampler({{&ogrid, std::nullopt}}, "value", Interpolation::isoparametric);
    const Octree otree = build_octree(oblocks, osampler, 8);
    std::size_t inside = 0;
    for (const OctreeLeaf& leaf : otree.leaves)
        for (int c = 0; c < 8; ++c) {
            const OctreeNode& node = otree.nodes[leaf.node];
            const glm::dvec2 xy((c & 1) ? node.hi.x : node.lo.x, (c & 2) ? node.hi.y : node.lo.y);
            if (glm::length(xy) < 0.45) {
                EXPECT_TRUE(std::isnan(leaf.corners[c]));
                ++inside;
            }
        }
    EXPECT_GT(inside, 0u);
}

}  // namespace
}  // namespace hexray

#include "resample/octree_build.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexray {
namespace {

// While building: each node's samples (indices into the input), kept for
// leaves only (a split hands them to its children).
class Inserter {
public:
    Inserter(std::span<const OctreeSample> samples, std::size_t max_samples)
        : samples_(samples), max_samples_(std::max<std::size_t>(max_samples, 1)) {}

    void insert(Octree& tree, std::uint32_t s) {
        std::uint32_t n = 0;
        while (!tree.nodes[n].is_leaf()) n = tree.nodes[n].first_child + octant(tree.nodes[n], samples_[s].p);
        held(n).push_back(s);
        split_while_full(tree, n);
    }

    // Leaves in node order, each with its count and hint: the cell of its
    // first sample (in input order), else its nearest ancestor's first one.
    void finish(Octree& tree) {
        constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
        std::vector<std::uint32_t> first(tree.nodes.size(), none);
        // Children come after their parent, so one pass from the back sees them first.
        for (std::size_t n = tree.nodes.size(); n-- > 0;) {
            const OctreeNode& node = tree.nodes[n];
            if (node.is_leaf()) {
                if (n < held_.size() && !held_[n].empty()) first[n] = *std::min_element(held_[n].begin(), held_[n].end());
            } else {
                for (std::uint32_t c = 0; c < 8; ++c) first[n] = std::min(first[n], first[node.first_child + c]);
            }
        }
        std::vector<OctreeCellHint> hint(tree.nodes.size());
        for (std::uint32_t n = 0; n < tree.nodes.size(); ++n) {
            OctreeNode& node = tree.nodes[n];
            if (first[n] != none) hint[n] = samples_[first[n]].cell;
            if (!node.is_leaf()) {
                for (std::uint32_t c = 0; c < 8; ++c) hint[node.first_child + c] = hint[n];
                continue;
            }
            node.leaf = static_cast<std::uint32_t>(tree.leaves.size());
            OctreeLeaf leaf;
            leaf.node = n;
            leaf.corners.fill(std::numeric_limits<double>::quiet_NaN());
            leaf.samples = static_cast<std::uint32_t>(n < held_.size() ? held_[n].size() : 0);
            leaf.hint = hint[n];
            tree.leaves.push_back(leaf);
            tree.depth = std::max(tree.depth, static_cast<int>(node.depth));
        }
    }

private:
    static std::uint32_t octant(const OctreeNode& node, const glm::dvec3& p) {
        const glm::dvec3 mid = 0.5 * (node.lo + node.hi);
        return (p.x >= mid.x ? 1u : 0u) | (p.y >= mid.y ? 2u : 0u) | (p.z >= mid.z ? 4u : 0u);
    }
    std::vector<std::uint32_t>& held(std::uint32_t node) {
        if (held_.size() <= node) held_.resize(node + 1);
        return held_[node];
    }
    // Splits `n` while it holds too many; its samples may all fall in one
    // child, which then splits in turn.
    void split_while_full(Octree& tree, std::uint32_t n) {
        if (held(n).size() <= max_samples_ || tree.nodes[n].depth >= kMaxOctreeDepth) return;
        const OctreeNode parent = tree.nodes[n];
        const auto first = static_cast<std::uint32_t>(tree.nodes.size());
        const glm::dvec3 mid = 0.5 * (parent.lo + parent.hi);
        for (std::uint32_t c = 0; c < 8; ++c) {
            OctreeNode child;
            child.lo = {(c & 1) ? mid.x : parent.lo.x, (c & 2) ? mid.y : parent.lo.y, (c & 4) ? mid.z : parent.lo.z};
            child.hi = {(c & 1) ? parent.hi.x : mid.x, (c & 2) ? parent.hi.y : mid.y, (c & 4) ? parent.hi.z : mid.z};
            child.depth = static_cast<std::uint8_t>(parent.depth + 1);
            tree.nodes.push_back(child);
        }
        tree.nodes[n].first_child = first;
        std::vector<std::uint32_t> moving = std::move(held(n));
        held(n).clear();
        for (std::uint32_t s : moving) held(first + octant(parent, samples_[s].p)).push_back(s);
        for (std::uint32_t c = 0; c < 8; ++c) split_while_full(tree, first + c);
    }

    std::span<const OctreeSample> samples_;
    std::size_t max_samples_;
    std::vector<std::vector<std::uint32_t>> held_;
};

glm::dvec3 corner_point(const OctreeNode& node, int c) {
    return {(c & 1) ? node.hi.x : node.lo.x, (c & 2) ? node.hi.y : node.lo.y, (c & 4) ? node.hi.z : node.lo.z};
}

}  // namespace

std::vector<OctreeSample> octree_samples(const CurvilinearGrid& grid, std::uint32_t block, const glm::dvec3& lo,
                                         const glm::dvec3& hi) {
    const GridDims d = grid.dims();
    std::vector<OctreeSample> out;
    out.reserve(grid.node_count());
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const std::size_t n = grid.node_index(i, j, k);
                const glm::dvec3& p = grid.points()[n];
                if (!grid.is_valid(n) || glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi))) continue;
                // A cell this node is a corner of: the one it is corner 0 of, within the cells.
                const std::size_t ci = std::min(i, d.nx - 2), cj = std::min(j, d.ny - 2), ck = std::min(k, d.nz - 2);
                const auto cell = static_cast<std::uint32_t>(ci + (d.nx - 1) * (cj + (d.ny - 1) * ck));
                out.push_back({p, {block, cell}});
            }
    return out;
}

Octree insert_octree_samples(std::span<const OctreeSample> samples, const glm::dvec3& lo, const glm::dvec3& hi,
                             std::size_t max_samples) {
    Octree tree;
    OctreeNode root;
    root.lo = lo;
    root.hi = hi;
    tree.nodes.push_back(root);
    Inserter inserter(samples, max_samples);
    for (std::uint32_t s = 0; s < samples.size(); ++s) inserter.insert(tree, s);
    inserter.finish(tree);
    tree.sample_count = samples.size();
    return tree;
}

// Neighbouring leaves share corners, bit for bit (every coordinate is a copy
// of one split's midpoint), so each distinct point is interpolated once: the
// corners sorted by position, the distinct ones shared out in chunks over the
// threads, each chunk's walk starting near its next point.
void fill_octree_corners(Octree& tree, const CurvilinearSampler& sampler) {
    struct Corner {
        glm::dvec3 p;
        std::uint32_t slot;  // leaf · 8 + corner
    };
    std::vector<Corner> corners;
    corners.reserve(tree.leaves.size() * 8);
    for (std::uint32_t l = 0; l < tree.leaves.size(); ++l)
        for (int c = 0; c < 8; ++c) corners.push_back({corner_point(tree.nodes[tree.leaves[l].node], c), l * 8u + c});
    const auto before = [](const Corner& a, const Corner& b) {
        return a.p.z != b.p.z ? a.p.z < b.p.z : a.p.y != b.p.y ? a.p.y < b.p.y : a.p.x < b.p.x;
    };
    std::sort(corners.begin(), corners.end(), before);
    std::vector<std::size_t> distinct;  // the first of each run of equal points
    for (std::size_t i = 0; i < corners.size(); ++i)
        if (i == 0 || corners[i].p != corners[i - 1].p) distinct.push_back(i);
    distinct.push_back(corners.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, distinct.size() - 1, 256),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          LocatorHint hint;
                          for (std::size_t d = range.begin(); d != range.end(); ++d) {
                              const auto v = sampler.value(corners[distinct[d]].p, hint);
                              const double value = v ? *v : std::numeric_limits<double>::quiet_NaN();
                              for (std::size_t i = distinct[d]; i < distinct[d + 1]; ++i)
                                  tree.leaves[corners[i].slot / 8].corners[corners[i].slot % 8] = value;
                          }
                      });
}

Octree build_octree(std::span<const CurvilinearGrid* const> blocks, const CurvilinearSampler& sampler,
                         std::size_t max_samples) {
    const auto start = std::chrono::steady_clock::now();
    const glm::dvec3 lo = sampler.bounds_min(), hi = sampler.bounds_max();
    std::vector<OctreeSample> samples;
    for (std::uint32_t b = 0; b < blocks.size(); ++b) {
        const auto mine = octree_samples(*blocks[b], b, lo, hi);
        samples.insert(samples.end(), mine.begin(), mine.end());
    }
    Octree tree = insert_octree_samples(samples, lo, hi, max_samples);
    fill_octree_corners(tree, sampler);
    tree.build_time = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
    return tree;
}

std::uint64_t max_octree_nodes(std::uint64_t samples, std::uint64_t max_samples) {
    const std::uint64_t splits_per_depth = samples / (max_samples + 1);
    return 1 + 8 * splits_per_depth * static_cast<std::uint64_t>(kMaxOctreeDepth);
}

}  // namespace hexray

#pragma once
// R §6's octree over a curvilinear volume, as plain data: a box split into
// eight wherever it held more than a threshold of the grid's nodes, and at
// each leaf's eight corners the field's value interpolated from the
// curvilinear grid (NaN where a corner lies outside every usable cell).
// resample/octree_build.h makes one; primitives/octree_volume.h renders it.
// It lives in grid/ (data and samplers) so both layers see it.

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

/// The deepest a node may lie below the root (the root is depth 0). Nodes
/// there never split, however many samples they hold: coincident samples
/// (a collapsed cell's nodes, a seam repeated bit for bit) would otherwise
/// split forever. A leaf there is 2^-16 of the box; the blunt fin's finest
/// leaves stop at depth 13 (max_samples 2) by the threshold alone.
inline constexpr int kMaxOctreeDepth = 16;

inline constexpr std::uint32_t kNoOctreeChild = ~0u;

struct OctreeNode {
    glm::dvec3 lo{0.0}, hi{0.0};
    /// Its eight children are nodes first_child + 0..7, child c's octant
    /// being bit 0: upper x, bit 1: upper y, bit 2: upper z; kNoOctreeChild
    /// for a leaf.
    std::uint32_t first_child = kNoOctreeChild;
    std::uint32_t leaf = 0;  // a leaf's index into Octree::leaves
    std::uint8_t depth = 0;
    bool is_leaf() const { return first_child == kNoOctreeChild; }
};

/// A cell of the curvilinear grid near a leaf: the locator's start there.
struct OctreeCellHint {
    std::uint32_t block = 0;
    std::uint32_t cell = ~0u;  // ~0u: none (the leaf and its ancestors held no sample)
};

struct OctreeLeaf {
    std::uint32_t node = 0;
    /// The field at corner c (bit 0: hi.x, bit 1: hi.y, bit 2: hi.z); NaN
    /// outside the grid's usable cells.
    std::array<double, 8> corners{};
    std::uint32_t samples = 0;  // grid nodes inserted into it
    OctreeCellHint hint;        // the cell of its first sample (else its nearest ancestor's)

    /// Every corner has a value: the leaf is drawn.
    bool is_complete() const {
        for (double v : corners)
            if (std::isnan(v)) return false;
        return true;
    }
    bool is_empty() const {
        for (double v : corners)
            if (!std::isnan(v)) return false;
        return true;
    }
};

struct Octree {
    std::vector<OctreeNode> nodes;  // nodes[0]: the root, the grid's box
    std::vector<OctreeLeaf> leaves;
    int depth = 0;                  // the deepest leaf's
    std::size_t sample_count = 0;   // nodes inserted
    std::chrono::nanoseconds build_time{0};  // inserting and interpolating, where measured

    const OctreeNode& root() const { return nodes.front(); }
    /// Bytes per node and leaf, for memory estimates.
    static constexpr std::size_t kBytesPerNode = sizeof(OctreeNode) + sizeof(OctreeLeaf);
};

/// The trilinear interpolant of a leaf's corners at local coordinates u in [0, 1]³.
inline double octree_trilinear(const std::array<double, 8>& c, const glm::dvec3& u) {
    const double x00 = c[0] + u.x * (c[1] - c[0]), x10 = c[2] + u.x * (c[3] - c[2]);
    const double x01 = c[4] + u.x * (c[5] - c[4]), x11 = c[6] + u.x * (c[7] - c[6]);
    const double y0 = x00 + u.y * (x10 - x00), y1 = x01 + u.y * (x11 - x01);
    return y0 + u.z * (y1 - y0);
}

}  // namespace hexray

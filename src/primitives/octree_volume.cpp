#include "primitives/octree_volume.h"

#include <algorithm>
#include <atomic>
#include <limits>

#include "core/error.h"

namespace hexray {
namespace {

std::atomic<std::uint64_t> next_serial{1};

glm::dvec3 box_corner(const glm::dvec3& lo, const glm::dvec3& hi, int c) {
    return {(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
}

// Ray–box slab test: the (t_entry, t_exit) inside [lo, hi], if any.
std::optional<std::pair<double, double>> ray_box(const Ray& ray, const glm::dvec3& lo, const glm::dvec3& hi) {
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < lo[a] || o > hi[a]) return std::nullopt;
            continue;
        }
        double near = (lo[a] - o) / d, far = (hi[a] - o) / d;
        if (near > far) std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
    }
    if (!(t0 < t1)) return std::nullopt;
    return std::pair{t0, t1};
}

double smallest_edge(const OctreeNode& node) {
    const glm::dvec3 e = node.hi - node.lo;
    return std::min({e.x, e.y, e.z});
}

// The step for central differences in `original` sampling: a quarter of the
// smallest leaf's shortest edge (leaves are smallest where the grid is finest).
double gradient_step(const Octree& tree) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const OctreeLeaf& leaf : tree.leaves) smallest = std::min(smallest, smallest_edge(tree.nodes[leaf.node]));
    return std::isfinite(smallest) && smallest > 0.0 ? 0.25 * smallest : 1e-6;
}

}  // namespace

OctreeVolume::OctreeVolume(std::shared_ptr<const Octree> tree, std::shared_ptr<const CurvilinearSampler> sampler,
                           const OctreeVolumeSettings& settings, VolumeStyle style)
    : BatchedVolume(std::move(style), false, gradient_step(*tree)),
      tree_(std::move(tree)),
      sampler_(std::move(sampler)),
      sampling_(settings.sampling),
      boundary_(settings.boundary),
      step_(settings.step),
      serial_(next_serial.fetch_add(1)) {
    if (sampling_ == OctreeSampling::original && !sampler_)
        throw std::invalid_argument("OctreeVolume: original sampling needs the curvilinear sampler");
    how_ = classify_leaves();
}

std::vector<std::uint8_t> OctreeVolume::classify_leaves() const {
    std::vector<std::uint8_t> how(tree_->leaves.size(), kSkipped);
    for (std::size_t l = 0; l < how.size(); ++l) {
        const OctreeLeaf& leaf = tree_->leaves[l];
        // Only a leaf the grid certainly misses (no node in it, no corner inside) has nothing to give.
        const bool may_hold_grid = leaf.samples > 0 || !leaf.is_empty();
        if (sampling_ == OctreeSampling::original) {
            how[l] = may_hold_grid ? kFromGrid : kSkipped;
            continue;
        }
        if (!leaf.is_complete()) {
            how[l] = sampler_ && boundary_ == OctreeBoundary::grid && may_hold_grid ? kFromGrid : kSkipped;
            continue;
        }
        const auto [lo, hi] = std::minmax_element(leaf.corners.begin(), leaf.corners.end());
        // The trilinear interpolant stays within its corners' range.
        bool visible = style().transfer.max_opacity(*lo, *hi) > 0.0;
        for (const Isosurface& iso : style().isosurfaces) visible = visible || (*lo <= iso.value && iso.value <= *hi);
        how[l] = visible ? kFromCorners : kSkipped;
    }
    return how;
}

double OctreeVolume::leaf_step(std::uint32_t leaf) const {
    const double own = 0.5 * smallest_edge(tree_->nodes[tree_->leaves[leaf].node]);
    return step_ > 0.0 ? std::min(own, step_) : own;
}

std::vector<ScreenFootprint> OctreeVolume::prepare(const Camera& camera) {
    FootprintBuilder builder(camera);
    const OctreeNode& root = tree_->root();
    for (int c = 0; c < 8; ++c) builder.add(footprint_point(camera, box_corner(root.lo, root.hi, c)));
    return {builder.finish()};
}

Bounds OctreeVolume::world_bounds() const {
    Bounds b;
    b.add(tree_->root().lo);
    b.add(tree_->root().hi);
    return b;
}

void OctreeVolume::intersect(const Ray& ray, std::span<const ElementId>, std::uint32_t self,
                             IntersectionList& list) const {
    const auto hit = ray_box(ray, tree_->root().lo, tree_->root().hi);
    if (!hit) return;
    const double ta = std::max(hit->first, ray.t_min), tb = std::min(hit->second, ray.t_max);
    if (ta < tb) visit(ray, 0, ta, tb, self, list);
}

// The ray's interval in `node` is cut where it crosses the node's three
// mid-planes; each piece lies in one child (the one holding its middle), and
// neighbouring leaves share the cut's depth exactly, so spans neither
// overlap nor leave gaps.
void OctreeVolume::visit(const Ray& ray, std::uint32_t n, double ta, double tb, std::uint32_t self,
                         IntersectionList& list) const {
    const OctreeNode& node = tree_->nodes[n];
    if (node.is_leaf()) {
        if (how_[node.leaf] == kSkipped) return;
        list.add(Intersection{ta, self, node.leaf, IntersectionKind::volume_entry, leaf_step(node.leaf), 0.0});
        list.add(Intersection{tb, self, node.leaf, IntersectionKind::volume_exit, 0.0, 0.0});
        return;
    }
    const glm::dvec3 mid = 0.5 * (node.lo + node.hi);
    std::array<double, 5> cuts{ta, tb, tb, tb, tb};
    std::size_t count = 1;
    for (int a = 0; a < 3; ++a) {
        if (ray.direction[a] == 0.0) continue;
        const double t = (mid[a] - ray.origin[a]) / ray.direction[a];
        if (t > ta && t < tb) cuts[count++] = t;
    }
    cuts[count++] = tb;
    std::sort(cuts.begin(), cuts.begin() + count);
    for (std::size_t i = 0; i + 1 < count; ++i) {
        if (!(cuts[i] < cuts[i + 1])) continue;
        const glm::dvec3 p = ray.at(0.5 * (cuts[i] + cuts[i + 1]));
        const std::uint32_t octant = (p.x >= mid.x ? 1u : 0u) | (p.y >= mid.y ? 2u : 0u) | (p.z >= mid.z ? 4u : 0u);
        visit(ray, node.first_child + octant, cuts[i], cuts[i + 1], self, list);
    }
}

std::optional<double> OctreeVolume::value_at(const glm::dvec3& world, std::uint32_t element, FieldRole,
                                             VolumeRayState* state) const {
    if (how_[element] == kFromGrid) return original_value(world, element, state);
    const OctreeLeaf& leaf = tree_->leaves[element];
    const OctreeNode& node = tree_->nodes[leaf.node];
    const glm::dvec3 u = glm::clamp((world - node.lo) / (node.hi - node.lo), glm::dvec3(0.0), glm::dvec3(1.0));
    const double v = octree_trilinear(leaf.corners, u);
    if (std::isnan(v)) return std::nullopt;
    return v;
}

// Each ray's first point starts the locator at its leaf's cell; later
// points walk on from the previous one, which is nearer still.
std::optional<double> OctreeVolume::original_value(const glm::dvec3& world, std::uint32_t leaf,
                                                   VolumeRayState* state) const {
    struct Walk {
        std::uint64_t volume = 0;
        LocatorHint hint;
    };
    thread_local Walk walk;
    const bool new_ray = state && state->hint_element == ~0u;
    if (walk.volume != serial_ || new_ray) {
        walk.volume = serial_;
        walk.hint = LocatorHint{};
        const OctreeCellHint& start = tree_->leaves[leaf].hint;
        if (start.cell != ~0u) {
            walk.hint.has_previous = true;
            walk.hint.previous.block = start.block;
            walk.hint.previous.cell = start.cell;
        }
    }
    if (state) state->hint_element = leaf;
    return sampler_->value(world, walk.hint);
}

glm::dvec3 OctreeVolume::gradient_at(const glm::dvec3& world, std::uint32_t element) const {
    if (how_[element] == kFromGrid) return central_differences(*this, world, element);
    const OctreeLeaf& leaf = tree_->leaves[element];
    const OctreeNode& node = tree_->nodes[leaf.node];
    const glm::dvec3 size = node.hi - node.lo;
    const glm::dvec3 u = glm::clamp((world - node.lo) / size, glm::dvec3(0.0), glm::dvec3(1.0));
    const auto& c = leaf.corners;
    // d/du of the trilinear form, each axis's difference blended over the other two.
    const auto blend = [](double a, double b, double t) { return a + t * (b - a); };
    const double dx = blend(blend(c[1] - c[0], c[3] - c[2], u.y), blend(c[5] - c[4], c[7] - c[6], u.y), u.z);
    const double dy = blend(blend(c[2] - c[0], c[3] - c[1], u.x), blend(c[6] - c[4], c[7] - c[5], u.x), u.z);
    const double dz = blend(blend(c[4] - c[0], c[5] - c[1], u.x), blend(c[6] - c[2], c[7] - c[3], u.x), u.y);
    return {dx / size.x, dy / size.y, dz / size.z};
}

}  // namespace hexray

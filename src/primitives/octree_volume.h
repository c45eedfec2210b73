#pragma once
// R §6's hierarchical volume: an octree (grid/octree.h, built by
// resample/octree_build.h) whose leaves are drawn as rectilinear cells. A
// ray descends the tree front to back, cutting its interval at each node's
// three mid-planes, and hands the ray integrator one span per leaf it
// crosses, sampled at a step that follows the leaf's size (half its
// shortest edge, never more than the object's `step`). Leaves whose corner
// values are invisible and hold no isosurface level get no span, nor do
// leaves the grid misses (every corner empty, no node inside). Two ways to
// take values (R §6's two):
//  - leaf: trilinear between the leaf's eight corners. A leaf with an empty
//    corner straddles the grid's boundary (the O-grid's wall): R's octree
//    leaves it empty, which leaves a gap up to a leaf wide along every
//    curved boundary; given the sampler, such a leaf takes the grid's values
//    instead (as `original` does), so the boundary stays where the grid has
//    it — at a price: where big leaves straddle a boundary (the O-grid's
//    outer circle), much of the volume is sampled through the point locator.
//    With OctreeBoundary::empty, or without a sampler, it gets no span;
//  - original: the octree only starts each ray's point location (the cell of
//    the first sample in the leaf the ray first samples); values come from
//    the curvilinear sampler, as a curvilinear volume's do.

#include <memory>

#include "grid/curvilinear_sampler.h"
#include "grid/octree.h"
#include "primitives/volume_primitive.h"

namespace hexray {

enum class OctreeSampling { leaf, original };
/// What `leaf` sampling does in a leaf with an empty corner: take the grid's
/// values there, or leave it empty (R's octree as written: faster, with a
/// gap up to a leaf wide along every curved boundary).
enum class OctreeBoundary { grid, empty };

struct OctreeVolumeSettings {
    OctreeSampling sampling = OctreeSampling::leaf;
    double step = 0.0;  // world units: the most a leaf's step may be; 0: the leaves' own
    OctreeBoundary boundary = OctreeBoundary::grid;
};

class OctreeVolume final : public BatchedVolume<OctreeVolume> {
public:
    /// `sampler` (its field 0 is the tree's field) is needed for `original`
    /// sampling; for `leaf` it may be null (leaves straddling the grid's
    /// boundary then get no span).
    OctreeVolume(std::shared_ptr<const Octree> tree, std::shared_ptr<const CurvilinearSampler> sampler,
                 const OctreeVolumeSettings& settings, VolumeStyle style);

    std::string_view kind() const override { return "octree_volume"; }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override;
    void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                   IntersectionList& list) const override;
    /// The object's `step` when given; else 0: every leaf its own.
    double preferred_step() const override { return step_; }
    Bounds world_bounds() const override;

    /// A leaf's sample step: half its shortest edge, at most `step`.
    double leaf_step(std::uint32_t leaf) const;
    /// Whether a ray through the leaf gets a span there.
    bool leaf_drawn(std::uint32_t leaf) const { return how_[leaf] != kSkipped; }
    /// Whether its values come from the curvilinear grid rather than its corners.
    bool leaf_from_grid(std::uint32_t leaf) const { return how_[leaf] == kFromGrid; }
    const Octree& tree() const { return *tree_; }

    std::optional<double> value_at(const glm::dvec3& world, std::uint32_t element, FieldRole role,
                                   VolumeRayState* state) const override;
    /// leaf: the trilinear interpolant's own; original: central differences.
    glm::dvec3 gradient_at(const glm::dvec3& world, std::uint32_t element) const override;

private:
    void visit(const Ray& ray, std::uint32_t node, double ta, double tb, std::uint32_t self,
               IntersectionList& list) const;
    std::vector<std::uint8_t> classify_leaves() const;
    std::optional<double> original_value(const glm::dvec3& world, std::uint32_t leaf, VolumeRayState* state) const;

    std::shared_ptr<const Octree> tree_;
    std::shared_ptr<const CurvilinearSampler> sampler_;
    OctreeSampling sampling_;
    OctreeBoundary boundary_;
    double step_;
    std::uint64_t serial_;              // this volume among all made, for the per-thread locator hint
    // Per leaf: no span, trilinear between its corners, or the grid's values.
    static constexpr std::uint8_t kSkipped = 0, kFromCorners = 1, kFromGrid = 2;
    std::vector<std::uint8_t> how_;
};

}  // namespace hexray

#pragma once
// R §6's hierarchical volume: an octree (grid/octree.h, built by
// resample/octree_build.h) whose leaves are drawn as rectilinear cells. A
// ray descends the tree front to back, cutting its interval at each node's
// three mid-planes, and hands the ray integrator one span per leaf it
// crosses, sampled at a step that follows the leaf's size (half its
// shortest edge, never more than the object's `step`). Leaves with an empty
// corner (outside the grid) and leaves whose corner values are invisible and
// hold no isosurface level get no span. Two ways to take values (R §6's two):
//  - leaf: trilinear between the leaf's eight corners;
//  - original: the octree only starts each ray's point location (the cell of
//    the first sample in the leaf the ray first samples); values come from
//    the curvilinear sampler, as a curvilinear volume's do.

#include <memory>

#include "grid/curvilinear_sampler.h"
#include "grid/octree.h"
#include "primitives/volume_primitive.h"

namespace hexray {

enum class OctreeSampling { leaf, original };

struct OctreeVolumeSettings {
    OctreeSampling sampling = OctreeSampling::leaf;
    double step = 0.0;  // world units: the most a leaf's step may be; 0: the leaves' own
};

class OctreeVolume final : public BatchedVolume<OctreeVolume> {
public:
    /// `sampler` (its field 0 is the tree's field) is needed for `original`
    /// sampling only; it may be null for `leaf`.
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
    bool leaf_drawn(std::uint32_t leaf) const { return drawn_[leaf] != 0; }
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
    double step_;
    std::uint64_t serial_;              // this volume among all made, for the per-thread locator hint
    std::vector<std::uint8_t> drawn_;   // per leaf
};

}  // namespace hexray

#pragma once
// A rectilinear volume (R §3.1): placed in the world by a transform; the ray
// enters and leaves through the grid's bounding box, found in grid space.

#include <memory>
#include <optional>

#include "core/transform.h"
#include "grid/rectilinear_sampler.h"
#include "grid/value_range_blocks.h"
#include "primitives/rectilinear_marcher.h"
#include "primitives/volume_primitive.h"

namespace hexray {

struct RectilinearVolumeSettings {
    std::string field;
    std::string color_field;  // empty: colour from `field` too
    Interpolation interpolation = Interpolation::trilinear;
    double step = 0.0;        // world units; 0: half the smallest spacing
    bool skip_empty_space = true;
    /// The fast marcher (primitives/rectilinear_marcher.h) for sampled spans
    /// where it applies; false: the general sampler always, for comparison.
    bool fast_march = true;
    /// Whether adaptive refinement must trace every pixel of the volume's
    /// footprint (Renderable::has_sharp_features); unset: the volumes' rule
    /// (isosurfaces or a steep transfer function). false suits isosurfaces
    /// that are large on screen: refinement finds their silhouettes as it
    /// finds any edge, and interpolates the rest.
    std::optional<bool> sharp_features;
};

class RectilinearVolume final : public BatchedVolume<RectilinearVolume> {
public:
    /// Throws InputError (from the grid) when a field is missing.
    RectilinearVolume(std::shared_ptr<const RectilinearGrid> grid, const RectilinearVolumeSettings& settings,
                      const Transform& placement, VolumeStyle style);
    RectilinearVolume(const RectilinearVolume&) = delete;  // the marcher points into it
    RectilinearVolume& operator=(const RectilinearVolume&) = delete;

    std::string_view kind() const override { return "rectilinear_volume"; }
    bool has_sharp_features() const override {
        return sharp_features_ ? *sharp_features_ : VolumePrimitive::has_sharp_features();
    }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override;
    void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                   IntersectionList& list) const override;
    double preferred_step() const override { return step_; }
    /// The grid's box, placed: its 8 corners moved by the transform.
    Bounds world_bounds() const override;

    const RectilinearGrid& grid() const { return *grid_; }

    std::optional<double> value_at(const glm::dvec3& world, std::uint32_t element, FieldRole role,
                                   VolumeRayState* state) const override;
    /// Central differences of the interpolated field, one-sided at the
    /// grid's faces (the sampler clamps a point outside onto the face, so a
    /// neighbour out there would shrink the gradient's component across it).
    glm::dvec3 gradient_at(const glm::dvec3& world, std::uint32_t element) const override {
        return central_differences(*this, world, element, [this](const glm::dvec3& p) { return in_box(p); });
    }
    bool is_empty_space(const glm::dvec3& world, std::uint32_t element, double& representative) const override;
    /// The marcher's, where there is one: a uniform grid, every node valid,
    /// trilinear, one field, directional and ambient lights.
    std::optional<bool> composite_sampled(const Ray& ray, std::uint32_t element, const SampledStretch& stretch,
                                          std::span<const Light> lights, PreviousSample& previous, Pixel& pixel,
                                          std::vector<double>* crossings) const override;
    /// The marcher's pre-integration, where it has one (as composite_sampled).
    std::optional<bool> composite_preintegrated(const Ray& ray, std::uint32_t element, const SampledStretch& stretch,
                                                std::span<const Light> lights, PreviousSample& previous, Pixel& pixel,
                                                std::vector<double>* crossings) const override;
    /// Null where the general sampler does all the work.
    RectilinearMarcher* marcher() { return marcher_.get(); }

private:
    std::vector<std::uint8_t> classify_blocks() const;
    /// Whether a world point lies in the grid's box (faces included), on
    /// every axis the grid spans.
    bool in_box(const glm::dvec3& world) const;

    std::shared_ptr<const RectilinearGrid> grid_;
    RectilinearSampler sampler_;
    const NamedField* field_;
    const NamedField* color_field_;
    Interpolation interpolation_;
    Transform placement_;
    double step_;
    std::optional<bool> sharp_features_;
    glm::dvec3 box_lo_, box_hi_;  // the grid's bounds, asked of every ray
    std::optional<ValueRangeBlocks> blocks_;
    std::vector<std::uint8_t> block_invisible_;
    std::unique_ptr<RectilinearMarcher> marcher_;
};

/// Half the smallest world-space spacing of the grid's planes under `placement`.
double default_volume_step(const RectilinearGrid& grid, const Transform& placement);

}  // namespace hexray

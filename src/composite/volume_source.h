#pragma once
// What the ray integrator (composite/ray_integrator.h) asks of a volume: the
// field's values and gradients at points of one of its elements, a batch at a
// time, so the integrator's inner loop makes one virtual call per batch and
// none per sample. The volumes (primitives/) implement it; they traverse and
// supply values, and never composite.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "composite/integration.h"
#include "composite/pixel.h"
#include "composite/volume_style.h"
#include "core/light.h"
#include "core/ray.h"
#include "grid/hex_interpolation.h"
#include "grid/segment_cubic.h"

namespace hexray {

enum class FieldRole { opacity, color };

/// What a volume may carry from one point of a ray to the next: where the
/// last point lay inside its element, for the next one's Newton iteration to
/// start from (a curvilinear cell's). The integrator keeps one per object per
/// ray; element ~0u: none.
struct VolumeRayState {
    std::uint32_t hint_element = ~0u;
    InversionHint hint;
};

/// One stretch [a, b] of a ray on the sampled integration with a single span
/// open: positions t0 + k·dt in [a, b), each standing for the ray nearer to it
/// than to its neighbours, cut at a and b; none inside: one sample at the
/// middle standing for all of it. Crossings are refined to `crossing_tolerance`.
struct SampledStretch {
    double a = 0.0, b = 0.0;
    double t0 = 0.0, dt = 0.0;
    double crossing_tolerance = 0.0;
};

/// The last sample of the span's volume group along the ray, if any: an
/// isosurface crossing between it and the next sample counts.
struct PreviousSample {
    bool valid = false;
    double t = 0.0, value = 0.0;
};

class VolumeSource {
public:
    virtual ~VolumeSource() = default;

    /// The values of the `role` field at ray.at(t[i]) inside `element`, into
    /// `out[i]` (NaN where the point's cell touches an empty node). Where the
    /// volume knows without interpolating that a point is invisible and near
    /// no isosurface (empty-space skipping), it may set `skipped[i]` and put
    /// in `out[i]` a value on the same side of every isosurface level as the
    /// true one; `skipped` is empty for the colour field, else as long as `t`.
    virtual void values_along(const Ray& ray, std::uint32_t element, std::span<const double> t, FieldRole role,
                              VolumeRayState& state, std::span<double> out,
                              std::span<std::uint8_t> skipped) const = 0;
    /// The opacity field's gradients at ray.at(t[i]) inside `element`.
    virtual void gradients_along(const Ray& ray, std::uint32_t element, std::span<const double> t,
                                 std::span<glm::dvec3> out) const = 0;

    /// The opacity and colour fields along [ta, tb] inside `element` as cubics
    /// in the stretch's fraction (grid/segment_cubic.h), where the volume's
    /// interpolant is one there to within `tolerance` in value; false where
    /// it is not, or the volume cannot tell (the integrator then asks
    /// values_along for every value it needs). Leaves the ray's state where
    /// values_along would: at the stretch's back.
    virtual bool cubics_along(const Ray& /*ray*/, std::uint32_t /*element*/, double /*ta*/, double /*tb*/,
                              double /*tolerance*/, VolumeRayState& /*state*/, SegmentCubic& /*opacity*/,
                              SegmentCubic& /*color*/) const {
        return false;
    }

    /// True where each span is one cell, bounded by its faces, inside which
    /// the field is one smooth interpolant: pre-integration then breaks the
    /// span at its faces only, not at the shared positions, and subdivides
    /// where the field is not linear enough.
    virtual bool spans_are_cells() const { return false; }

    /// A volume may composite a stretch of its span itself, by the
    /// integrator's own sampled rule (positions and cut lengths of
    /// `stretch`, step-corrected opacity, lighting, isosurface crossings
    /// since `previous`, which it updates), when that span is the only one
    /// open and is sampled: a rectilinear volume marches its cells faster
    /// than the batches can. Returns nullopt where it does not (the
    /// integrator then does), else whether `pixel` became opaque; appends the
    /// crossings' depths to `crossings` when given.
    virtual std::optional<bool> composite_sampled(const Ray& /*ray*/, std::uint32_t /*element*/,
                                                  const SampledStretch& /*stretch*/, std::span<const Light> /*lights*/,
                                                  PreviousSample& /*previous*/, Pixel& /*pixel*/,
                                                  std::vector<double>* /*crossings*/) const {
        return std::nullopt;
    }

    /// The same for a pre-integrated span alone on the ray: the stretch's
    /// breakpoints are a, the positions t0 + k·dt strictly inside (a, b), and
    /// b, as RayIntegrator's own pre-integration has them; `previous` is the
    /// group's last value, which it updates.
    virtual std::optional<bool> composite_preintegrated(const Ray& /*ray*/, std::uint32_t /*element*/,
                                                        const SampledStretch& /*stretch*/,
                                                        std::span<const Light> /*lights*/,
                                                        PreviousSample& /*previous*/, Pixel& /*pixel*/,
                                                        std::vector<double>* /*crossings*/) const {
        return std::nullopt;
    }

    const VolumeStyle& style() const { return style_; }
    bool has_color_field() const { return has_color_field_; }
    /// Volumes of one group (the blocks of one multi-block grid) share the
    /// ray's isosurface state, so a crossing between two blocks is found.
    std::uint64_t volume_group() const { return group_; }
    void set_volume_group(std::uint64_t group) { group_ = group; }

protected:
    VolumeSource(VolumeStyle style, bool has_color_field);

private:
    VolumeStyle style_;
    bool has_color_field_;
    std::uint64_t group_;
};

}  // namespace hexray

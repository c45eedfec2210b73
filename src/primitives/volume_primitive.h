#pragma once
// The part of every volume renderable that knows nothing about its grid:
// turning values along the ray into samples (transfer function, step-corrected
// opacity, gradient shading) and isosurface crossings between samples. The
// rectilinear and curvilinear volumes supply only where the ray enters and
// leaves and what the field's value is at a point.

#include <optional>

#include "composite/volume_style.h"
#include "primitives/renderable.h"

namespace hexray {

enum class FieldRole { opacity, color };

class VolumePrimitive : public Renderable {
public:
    void shade(const Ray&, const Intersection&, const DepthInterval&, const ShadeContext&, Pixel&) const override {}
    void sample(const Ray& ray, const Intersection& entry, double t, double length, const ShadeContext& context,
                VolumeRayState& state, SampleMix& mix) const override;

    const VolumeStyle& style() const { return style_; }
    /// Isosurfaces and steep transfer functions (a full sweep of opacity or
    /// colour within kSmoothTransferChange⁻¹ of the domain, as M's narrow
    /// shells) draw thin features; otherwise a volume blends smoothly.
    bool has_sharp_features() const override {
        return !style_.isosurfaces.empty() || style_.transfer.steepest_change() > kSmoothTransferChange;
    }
    static constexpr double kSmoothTransferChange = 8.0;

protected:
    /// `gradient_step`: the world distance for central differences.
    VolumePrimitive(VolumeStyle style, bool has_color_field, double gradient_step);

    /// The field at a world point inside the span `entry` opened, or nullopt
    /// where the point's cell touches an empty node. `state`, when given, is
    /// the ray's state, whose hint a volume may read and update.
    virtual std::optional<double> value_at(const glm::dvec3& world, const Intersection& entry, FieldRole role,
                                           VolumeRayState* state) const = 0;

    /// True when the object knows, without interpolating, that the sample at
    /// `world` is invisible and crosses no isosurface; `representative` then
    /// holds a value on the same side of every isosurface level as the true one.
    virtual bool is_empty_space(const glm::dvec3& /*world*/, const Intersection& /*entry*/,
                                double& /*representative*/) const {
        return false;
    }

    /// The gradient of the opacity field; by default central differences of
    /// value_at, which a volume may replace by its interpolant's own.
    virtual glm::dvec3 gradient_at(const glm::dvec3& world, const Intersection& entry) const;

private:
    void add_isosurface_crossings(const Ray& ray, const Intersection& entry, const VolumeRayState& state, double t,
                                  double value, const ShadeContext& context, SampleMix& mix) const;
    glm::dvec3 lit(const glm::dvec3& albedo, const glm::dvec3& world, const Ray& ray, const Intersection& entry,
                   const ShadeContext& context) const;

    VolumeStyle style_;
    bool has_color_field_;
    double gradient_step_;
};

}  // namespace hexray

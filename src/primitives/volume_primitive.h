#pragma once
// What every volume renderable shares: it is a VolumeSource for the ray
// integrator (composite/ray_integrator.h), which applies the transfer
// function, isosurfaces and shading. A volume only traverses (intersect) and
// supplies the field at world points inside its elements: one per-point value
// hook and one gradient hook, which the batch calls the integrator makes
// (values_along, gradients_along) run through without a virtual call per
// point (BatchedVolume, instantiated for the final class).

#include <cmath>
#include <limits>
#include <optional>

#include "composite/volume_source.h"
#include "primitives/renderable.h"

namespace hexray {

class VolumePrimitive : public Renderable, public VolumeSource {
public:
    void shade(const Ray&, const Intersection&, const DepthInterval&, const ShadeContext&, Pixel&) const override {}
    const VolumeSource* volume_source() const override { return this; }

    /// Isosurfaces and steep transfer functions (a full sweep of opacity or
    /// colour within kSmoothTransferChange⁻¹ of the domain, as M's narrow
    /// shells) draw thin features; otherwise a volume blends smoothly.
    bool has_sharp_features() const override {
        return !style().isosurfaces.empty() || style().transfer.steepest_change() > kSmoothTransferChange;
    }
    static constexpr double kSmoothTransferChange = 8.0;

    /// The field at a world point inside element `element`, or nullopt where
    /// the point's cell touches an empty node. `state`, when given, is the
    /// ray's state, whose hint a volume may read and update.
    virtual std::optional<double> value_at(const glm::dvec3& world, std::uint32_t element, FieldRole role,
                                           VolumeRayState* state) const = 0;
    /// The gradient of the opacity field at a world point inside `element`.
    virtual glm::dvec3 gradient_at(const glm::dvec3& world, std::uint32_t element) const = 0;
    /// True when the object knows, without interpolating, that the sample at
    /// `world` is invisible and crosses no isosurface; `representative` then
    /// holds a value on the same side of every isosurface level as the true one.
    virtual bool is_empty_space(const glm::dvec3& /*world*/, std::uint32_t /*element*/,
                                double& /*representative*/) const {
        return false;
    }

protected:
    /// `gradient_step`: the world distance for central differences.
    VolumePrimitive(VolumeStyle style, bool has_color_field, double gradient_step);

    /// Every point is the volume's (value_at says where it has no value).
    struct AnyPoint {
        bool operator()(const glm::dvec3&) const { return true; }
    };
    /// Central differences of value_at, `gradient_step` apart; one-sided
    /// where a neighbour is empty or outside the volume (`holds(p)` false:
    /// for a volume whose value_at clamps such a point onto its boundary, a
    /// difference with it would shrink the gradient across the boundary),
    /// zero where both are.
    template <typename Volume, typename Holds = AnyPoint>
    glm::dvec3 central_differences(const Volume& self, const glm::dvec3& world, std::uint32_t element,
                                   Holds holds = {}) const {
        const auto at = [&](const glm::dvec3& p) { return self.Volume::value_at(p, element, FieldRole::opacity, nullptr); };
        const auto neighbour = [&](const glm::dvec3& p) { return holds(p) ? at(p) : std::optional<double>{}; };
        glm::dvec3 g(0.0);
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 offset(0.0);
            offset[a] = gradient_step_;
            const auto plus = neighbour(world + offset);
            const auto minus = neighbour(world - offset);
            const auto centre = (!plus || !minus) ? at(world) : std::nullopt;
            if (plus && minus) g[a] = (*plus - *minus) / (2.0 * gradient_step_);
            else if (plus && centre) g[a] = (*plus - *centre) / gradient_step_;
            else if (minus && centre) g[a] = (*centre - *minus) / gradient_step_;
        }
        return g;
    }

private:
    double gradient_step_;
};

/// A volume kind `Volume` (the final class, CRTP): the integrator's batch
/// calls run its value and gradient hooks directly, with no virtual call per
/// point.
template <typename Volume>
class BatchedVolume : public VolumePrimitive {
public:
    void values_along(const Ray& ray, std::uint32_t element, std::span<const double> t, FieldRole role,
                      VolumeRayState& state, std::span<double> out, std::span<std::uint8_t> skipped) const override {
        const Volume& self = static_cast<const Volume&>(*this);
        for (std::size_t i = 0; i < t.size(); ++i) {
            const glm::dvec3 world = ray.at(t[i]);
            if (!skipped.empty() && self.Volume::is_empty_space(world, element, out[i])) {
                skipped[i] = 1;
                continue;
            }
            const auto v = self.Volume::value_at(world, element, role, &state);
            out[i] = v ? *v : std::numeric_limits<double>::quiet_NaN();
        }
    }
    void gradients_along(const Ray& ray, std::uint32_t element, std::span<const double> t,
                         std::span<glm::dvec3> out) const override {
        const Volume& self = static_cast<const Volume&>(*this);
        for (std::size_t i = 0; i < t.size(); ++i) out[i] = self.Volume::gradient_at(ray.at(t[i]), element);
    }

protected:
    using VolumePrimitive::VolumePrimitive;
};

}  // namespace hexray

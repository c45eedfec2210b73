#include "primitives/volume_primitive.h"

#include "composite/isosurface.h"
#include "composite/sample_mix.h"
#include "composite/shading.h"

namespace hexray {

VolumePrimitive::VolumePrimitive(VolumeStyle style, bool has_color_field, double gradient_step)
    : style_(std::move(style)), has_color_field_(has_color_field), gradient_step_(gradient_step) {}

glm::dvec3 VolumePrimitive::gradient_at(const glm::dvec3& world, const Intersection& entry) const {
    glm::dvec3 g(0.0);
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 offset(0.0);
        offset[a] = gradient_step_;
        const auto plus = value_at(world + offset, entry, FieldRole::opacity, nullptr);
        const auto minus = value_at(world - offset, entry, FieldRole::opacity, nullptr);
        const auto centre = (!plus || !minus) ? value_at(world, entry, FieldRole::opacity, nullptr) : std::nullopt;
        // One-sided where a neighbour is empty; zero where both are.
        if (plus && minus) g[a] = (*plus - *minus) / (2.0 * gradient_step_);
        else if (plus && centre) g[a] = (*plus - *centre) / gradient_step_;
        else if (minus && centre) g[a] = (*centre - *minus) / gradient_step_;
    }
    return g;
}

glm::dvec3 VolumePrimitive::lit(const glm::dvec3& albedo, const glm::dvec3& world, const Ray& ray,
                                const Intersection& entry, const ShadeContext& context) const {
    const glm::dvec3 g = gradient_at(world, entry);
    const double magnitude = glm::length(g);
    if (!(magnitude > style_.gradient_threshold) || magnitude == 0.0) return albedo;
    return shade_phong(albedo, world, g / magnitude, -glm::normalize(ray.direction), context.lights, style_.material);
}

void VolumePrimitive::add_isosurface_crossings(const Ray& ray, const Intersection& entry, const VolumeRayState& state,
                                               double t, double value, const ShadeContext& context,
                                               SampleMix& mix) const {
    const auto along_ray = [&](double s) {
        const auto v = value_at(ray.at(s), entry, FieldRole::opacity, nullptr);
        return v ? *v : value;  // an empty cell between the samples: keep the bracket's end
    };
    const double tolerance = 1e-6 * std::max(context.samples.dt, 1e-300);
    for (const Isosurface& iso : style_.isosurfaces) {
        if (!crosses_level(state.previous_value, value, iso.value)) continue;
        const double crossing =
            refine_crossing(along_ray, state.previous_t, state.previous_value, t, value, iso.value, tolerance);
        const glm::dvec3 where = ray.at(crossing);
        const glm::dvec3 g = gradient_at(where, entry);
        const double magnitude = glm::length(g);
        const glm::dvec3 color = magnitude > 0.0
                                     ? shade_phong(iso.color, where, g / magnitude, -glm::normalize(ray.direction),
                                                   context.lights, style_.material)
                                     : iso.color;
        mix.add_surface(crossing, color, iso.opacity);
    }
}

void VolumePrimitive::sample(const Ray& ray, const Intersection& entry, double t, double length,
                             const ShadeContext& context, VolumeRayState& state, SampleMix& mix) const {
    const glm::dvec3 world = ray.at(t);
    double value = 0.0;
    const bool skipped = is_empty_space(world, entry, value);
    if (!skipped) {
        const auto v = value_at(world, entry, FieldRole::opacity, &state);
        if (!v) {  // an empty cell: transparent, and no crossing spans it
            state.has_previous = false;
            return;
        }
        value = *v;
    }
    if (state.has_previous && !style_.isosurfaces.empty())
        add_isosurface_crossings(ray, entry, state, t, value, context, mix);
    state.has_previous = true;
    state.previous_t = t;
    state.previous_value = value;
    if (skipped) return;

    const double alpha = style_.transfer.opacity_for_length(value, length);
    if (alpha <= 0.0) return;
    double color_value = value;
    if (has_color_field_) {
        const auto c = value_at(world, entry, FieldRole::color, nullptr);
        if (!c) return;
        color_value = *c;
    }
    glm::dvec3 color = style_.transfer.color(color_value);
    if (style_.shading) color = lit(color, world, ray, entry, context);
    mix.add_medium(color * alpha, alpha);
}

}  // namespace hexray

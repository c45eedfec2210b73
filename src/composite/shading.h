#pragma once
// Lighting models, knowing nothing of where the surface came from.

#include <span>

#include <glm/glm.hpp>

#include "core/light.h"

namespace hexray {

/// Lambertian ambient + diffuse (R §3.2):
///   albedo · Σ_lights intensity · light colour · (ambient ? 1 : max(0, n·l)).
/// `normal` must be unit length and face the viewer (two-sided lighting is the
/// caller's flip).
glm::dvec3 shade_lambert(const glm::dvec3& albedo, const glm::dvec3& position,
                         const glm::dvec3& normal, std::span<const Light> lights);

struct Material;

/// Phong: albedo · (ambient · Σ ambient lights + diffuse · Σ max(0, n·l))
/// + specular · Σ max(0, n·h)^shininess, with h the half vector between the
/// light and the viewer. `normal` is flipped to face the viewer first (a
/// gradient has no preferred side). `to_viewer` is a unit vector.
glm::dvec3 shade_phong(const glm::dvec3& albedo, const glm::dvec3& position, glm::dvec3 normal,
                       const glm::dvec3& to_viewer, std::span<const Light> lights, const Material& material);

/// The unit vector from `position` towards the light (zero for ambient light).
glm::dvec3 direction_to_light(const Light& light, const glm::dvec3& position);

}  // namespace hexray

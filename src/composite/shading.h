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

/// The unit vector from `position` towards the light (zero for ambient light).
glm::dvec3 direction_to_light(const Light& light, const glm::dvec3& position);

}  // namespace hexray

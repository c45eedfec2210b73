#include "composite/shading.h"

#include <algorithm>

namespace hexray {

glm::dvec3 direction_to_light(const Light& light, const glm::dvec3& position) {
    switch (light.type) {
        case Light::Type::directional: return -glm::normalize(light.direction);
        case Light::Type::point: {
            const glm::dvec3 d = light.position - position;
            const double len = glm::length(d);
            return len > 0.0 ? d / len : glm::dvec3(0.0);
        }
        case Light::Type::ambient: break;
    }
    return glm::dvec3(0.0);
}

glm::dvec3 shade_lambert(const glm::dvec3& albedo, const glm::dvec3& position,
                         const glm::dvec3& normal, std::span<const Light> lights) {
    glm::dvec3 irradiance(0.0);
    for (const Light& light : lights) {
        const double cosine = light.type == Light::Type::ambient
                                  ? 1.0
                                  : std::max(0.0, glm::dot(normal, direction_to_light(light, position)));
        irradiance += light.intensity * light.color * cosine;
    }
    return albedo * irradiance;
}

}  // namespace hexray

#include "composite/shading.h"

#include <algorithm>
#include <cmath>

#include "composite/volume_style.h"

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

glm::dvec3 shade_phong(const glm::dvec3& albedo, const glm::dvec3& position, glm::dvec3 normal,
                       const glm::dvec3& to_viewer, std::span<const Light> lights, const Material& material) {
    if (glm::dot(normal, to_viewer) < 0.0) normal = -normal;
    glm::dvec3 ambient(0.0), diffuse(0.0), specular(0.0);
    for (const Light& light : lights) {
        const glm::dvec3 radiance = light.intensity * light.color;
        if (light.type == Light::Type::ambient) {
            ambient += radiance;
            continue;
        }
        const glm::dvec3 l = direction_to_light(light, position);
        const double n_dot_l = glm::dot(normal, l);
        if (n_dot_l <= 0.0) continue;
        diffuse += radiance * n_dot_l;
        const glm::dvec3 half = l + to_viewer;
        const double half_length = glm::length(half);
        if (half_length > 0.0)
            specular += radiance * std::pow(std::max(0.0, glm::dot(normal, half / half_length)), material.shininess);
    }
    return albedo * (material.ambient * ambient + material.diffuse * diffuse) + material.specular * specular;
}

}  // namespace hexray

#include "composite/shading_ray.h"

#include <limits>

#include "composite/shading.h"
#include "composite/volume_style.h"

namespace hexray {

std::optional<RayPhong> RayPhong::for_ray(const glm::dvec3& direction, std::span<const Light> lights,
                                          const Material& material, double gradient_threshold, bool lit) {
    RayPhong r;
    const glm::dvec3 to_viewer = -glm::normalize(direction);
    r.to_viewer_ = glm::vec3(to_viewer);
    r.lit_ = lit;
    if (!lit) {
        r.threshold_ = std::numeric_limits<float>::infinity();  // no gradient lights a sample
        return r;
    }
    r.diffuse_ = static_cast<float>(material.diffuse);
    r.specular_ = static_cast<float>(material.specular);
    r.shininess_ = static_cast<float>(material.shininess);
    if (material.shininess >= 1.0 && material.shininess <= 1024.0 && material.shininess == std::floor(material.shininess))
        r.integer_shininess_ = static_cast<int>(material.shininess);
    r.threshold_ = static_cast<float>(gradient_threshold);
    glm::dvec3 ambient(0.0);
    for (const Light& light : lights) {
        const glm::dvec3 radiance = light.intensity * light.color;
        if (light.type == Light::Type::ambient) {
            ambient += radiance;
            continue;
        }
        if (light.type != Light::Type::directional || r.lights_ == kMaxDirectionalLights) return std::nullopt;
        const glm::dvec3 l = direction_to_light(light, glm::dvec3(0.0));
        const glm::dvec3 half = l + to_viewer;
        const double half_length = glm::length(half);
        r.l_[r.lights_] = glm::vec3(l);
        r.h_[r.lights_] = half_length > 0.0 ? glm::vec3(half / half_length) : glm::vec3(0.0f);
        r.radiance_[r.lights_] = glm::vec3(radiance);
        ++r.lights_;
    }
    r.ambient_ = glm::vec3(material.ambient * ambient);
    return r;
}

}  // namespace hexray

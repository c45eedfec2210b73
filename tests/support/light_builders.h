#pragma once
// Lights for the shading tests, built from their few parameters.

#include <glm/glm.hpp>

#include "core/light.h"

namespace hexray::test {

inline Light light_of(Light::Type type, double intensity, glm::dvec3 color) {
    Light l;
    l.type = type;
    l.intensity = intensity;
    l.color = color;
    return l;
}

inline Light ambient(double intensity, glm::dvec3 color = glm::dvec3(1.0)) {
    return light_of(Light::Type::ambient, intensity, color);
}

/// A directional light whose light travels along `travel`.
inline Light directional(glm::dvec3 travel, double intensity = 1.0, glm::dvec3 color = glm::dvec3(1.0)) {
    Light l = light_of(Light::Type::directional, intensity, color);
    l.direction = travel;
    return l;
}

inline Light point(glm::dvec3 position, double intensity = 1.0, glm::dvec3 color = glm::dvec3(1.0)) {
    Light l = light_of(Light::Type::point, intensity, color);
    l.position = position;
    return l;
}

}  // namespace hexray::test

#pragma once
// Lights for the shading tests, built from their few parameters.

#include <glm/glm.hpp>

#include "core/light.h"

namespace hexray::test {

inline Light ambient(double intensity, glm::dvec3 color = glm::dvec3(1.0)) {
    Light l;
    l.type = Light::Type::ambient;
    l.intensity = intensity;
    l.color = color;
    return l;
}

/// A directional light whose light travels along `travel`.
inline Light directional(glm::dvec3 travel, double intensity = 1.0, glm::dvec3 color = glm::dvec3(1.0)) {
    Light l;
    l.type = Light::Type::directional;
    l.direction = travel;
    l.intensity = intensity;
    l.color = color;
    return l;
}

inline Light point(glm::dvec3 position, double intensity = 1.0, glm::dvec3 color = glm::dvec3(1.0)) {
    Light l;
    l.type = Light::Type::point;
    l.position = position;
    l.intensity = intensity;
    l.color = color;
    return l;
}

}  // namespace hexray::test

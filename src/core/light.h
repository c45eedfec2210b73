#pragma once
#include <glm/glm.hpp>

namespace hexray {

/// A light of the scene. Lights have no distance fall-off: CFD scenes are
/// lit to be read, not to look photographic.
struct Light {
    enum class Type { directional, point, ambient };
    Type type = Type::directional;
    glm::dvec3 direction{-1.0, -1.0, -1.0};  // directional: the way the light travels
    glm::dvec3 position{0.0};                // point
    double intensity = 1.0;
    glm::dvec3 color{1.0};
};

}  // namespace hexray

#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

/// Triangles as they come from a file, an inline array or a built-in shape.
/// `normals` is empty or holds one normal per position.
struct MeshData {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace hexray

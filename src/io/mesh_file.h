#pragma once
#include <filesystem>

#include "core/mesh_data.h"

namespace hexray {

/// Reads the triangles of an OBJ or PLY file (ASCII or binary) through
/// assimp; polygons are split into triangles, vertices shared by position
/// (and normal, where the file has normals). Throws InputError naming the
/// file when it cannot be read or holds no triangles.
MeshData read_mesh(const std::filesystem::path& path);

}  // namespace hexray

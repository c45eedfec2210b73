#pragma once
// The one door to assimp, which costs every process that links it ~15 ms of
// start-up: it lives in libhexray_assimp.so (io/assimp_module/), loaded the
// first time a mesh file is read (io/module_loader.h).

#include <string>

#include "core/mesh_data.h"

namespace hexray {

struct MeshImporter {
    static constexpr int kAbiVersion = 1;
    int abi_version = kAbiVersion;
    /// The file's meshes, each placed by its node's transform, polygons split
    /// into fans; `all_have_normals` says whether every mesh had normals.
    /// Returns assimp's error, or empty on success: no exception crosses the
    /// module's edge.
    std::string (*read)(const std::string& path, MeshData& out, bool& all_have_normals) = nullptr;
};

/// Loaded on first use; std::runtime_error when it cannot be.
const MeshImporter& mesh_importer();

}  // namespace hexray

/// The module's one exported symbol.
extern "C" const void* hexray_mesh_importer();

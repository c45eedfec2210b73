// libhexray_assimp.so: io/mesh_importer.h's MeshImporter through assimp. The
// only file that includes assimp; see mesh_importer.h for why it is a module.

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "io/mesh_importer.h"

namespace hexray {
namespace {

glm::dvec3 to_glm(const aiVector3D& v) { return {v.x, v.y, v.z}; }

glm::dmat4 to_glm(const aiMatrix4x4& m) {
    // assimp is row-major, GLM column-major.
    glm::dmat4 r;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) r[col][row] = m[static_cast<unsigned>(row)][static_cast<unsigned>(col)];
    return r;
}

void append_mesh(const aiMesh& mesh, const glm::dmat4& to_world, MeshData& out, bool& all_have_normals) {
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(to_world)));
    all_have_normals = all_have_normals && mesh.HasNormals();
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        out.positions.push_back(glm::dvec3(to_world * glm::dvec4(to_glm(mesh.mVertices[i]), 1.0)));
        out.normals.push_back(mesh.HasNormals() ? normal_matrix * to_glm(mesh.mNormals[i]) : glm::dvec3(0.0));
    }
    // Polygons are split here as fans rather than by assimp's triangulation,
    // which aborts on some malformed binary PLY files (found by fuzzing). A fan
    // splits a convex polygon exactly; a concave one may be split wrongly.
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices < 3) continue;  // points and lines are not surfaces
        bool in_range = true;
        for (unsigned v = 0; v < face.mNumIndices; ++v) in_range = in_range && face.mIndices[v] < mesh.mNumVertices;
        if (!in_range) continue;
        for (unsigned v = 1; v + 1 < face.mNumIndices; ++v)
            out.triangles.push_back({first + face.mIndices[0], first + face.mIndices[v], first + face.mIndices[v + 1]});
    }
}

void append_node(const aiScene& scene, const aiNode& node, const glm::dmat4& parent, MeshData& out,
                 bool& all_have_normals) {
    const glm::dmat4 to_world = parent * to_glm(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
        append_mesh(*scene.mMeshes[node.mMeshes[i]], to_world, out, all_have_normals);
    for (unsigned i = 0; i < node.mNumChildren; ++i)
        append_node(scene, *node.mChildren[i], to_world, out, all_have_normals);
}

std::string read(const std::string& path, MeshData& out, bool& all_have_normals) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        const std::string error = importer.GetErrorString();
        return error.empty() ? std::string("assimp read no scene") : error;
    }
    all_have_normals = true;
    append_node(*scene, *scene->mRootNode, glm::dmat4(1.0), out, all_have_normals);
    return {};
}

const MeshImporter kImporter{MeshImporter::kAbiVersion, &read};

}  // namespace
}  // namespace hexray

extern "C" __attribute__((visibility("default"))) const void* hexray_mesh_importer() { return &hexray::kImporter; }

#include "io/mesh_file.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"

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

// Without normals, vertices that assimp kept apart (it splits OBJ groups into
// meshes) are one vertex where their positions are equal, so derived normals
// show no seams along group boundaries.
void weld_equal_positions(MeshData& mesh) {
    std::map<std::tuple<double, double, double>, std::uint32_t> first_at;
    std::vector<std::uint32_t> remap(mesh.positions.size());
    std::vector<glm::dvec3> welded;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3& p = mesh.positions[i];
        const auto [it, inserted] = first_at.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(welded.size()));
        if (inserted) welded.push_back(p);
        remap[i] = it->second;
    }
    for (auto& t : mesh.triangles)
        for (auto& v : t) v = remap[v];
    mesh.positions = std::move(welded);
}

// assimp 5.2's PLY parser trusts the header: a header that lacks its
// end_header line makes it read for ever at the end of the file, and a line
// it does not know (a misspelt "property") makes its triangulation fail an
// assertion and abort. So hexray reads the header of a file that starts with
// "ply" itself, as the PLY format defines it, and refuses what assimp would
// trip over. Files that do not start with "ply" are left to assimp.
// "element NAME COUNT", "property TYPE NAME" or "property list TYPE TYPE NAME".
void check_ply_declaration(const std::string& line, const SourceLocation& where) {
    static const std::set<std::string> kTypes = {"char",  "uchar",  "short", "ushort", "int",    "uint",
                                                 "float", "double", "int8",  "uint8",  "int16",  "uint16",
                                                 "int32", "uint32", "float32", "float64"};
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    const bool ok =
        w[0] == "element"
            ? w.size() == 3 && !w[2].empty() && w[2].find_first_not_of("0123456789") == std::string::npos
            : (w.size() == 3 && kTypes.count(w[1])) ||
                  (w.size() == 5 && w[1] == "list" && kTypes.count(w[2]) && kTypes.count(w[3]));
    if (!ok) {
        throw InputError(where, "'" + line + "' is not a PLY declaration",
                         w[0] == "element" ? "element NAME COUNT"
                                           : "property TYPE NAME or property list TYPE TYPE NAME");
    }
}

void check_ply_header(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || !line.starts_with("ply")) return;
    std::uint32_t line_number = 1;
    int formats = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.ends_with('\r')) line.pop_back();
        if (line == "end_header") {
            if (formats != 1)
                throw InputError(SourceLocation(path, line_number), "the PLY header has " + std::to_string(formats) +
                                 " format lines", "one 'format ascii|binary_little_endian|binary_big_endian 1.0'");
            return;
        }
        const std::string word = line.substr(0, line.find(' '));
        if (word == "format") {
            ++formats;
            if (line != "format ascii 1.0" && line != "format binary_little_endian 1.0" &&
                line != "format binary_big_endian 1.0")
                throw InputError(SourceLocation(path, line_number), "unknown PLY format '" + line + "'",
                                 "format ascii|binary_little_endian|binary_big_endian 1.0");
        } else if (word == "element" || word == "property") {
            check_ply_declaration(line, SourceLocation(path, line_number));
        } else if (word != "comment" && word != "obj_info") {
            throw InputError(SourceLocation(path, line_number), "'" + word + "' is not a PLY header keyword",
                             "format, element, property, comment, obj_info or end_header");
        }
    }
    throw InputError(SourceLocation(path), "the PLY header has no end_header line",
                     "a header that ends with 'end_header'");
}

}  // namespace

MeshData read_mesh(const std::filesystem::path& path) {
    const SourceLocation where{path};
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(where, "no such file", "an OBJ or PLY file");
    check_ply_header(path);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path.string(), aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        throw InputError(where, std::string("cannot read mesh: ") + importer.GetErrorString(), "an OBJ or PLY file");
    MeshData mesh;
    bool all_have_normals = true;
    append_node(*scene, *scene->mRootNode, glm::dmat4(1.0), mesh, all_have_normals);
    if (!all_have_normals) {  // derive them all, consistently
        mesh.normals.clear();
        weld_equal_positions(mesh);
    }
    if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangles", "at least one triangle");
    return mesh;
}

}  // namespace hexray

#include "io/mesh_file.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "io/mesh_importer.h"

namespace hexray {
namespace {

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
    MeshData mesh;
    bool all_have_normals = true;
    const std::string error = mesh_importer().read(path.string(), mesh, all_have_normals);
    if (!error.empty()) throw InputError(where, "cannot read mesh: " + error, "an OBJ or PLY file");
    if (!all_have_normals) {  // derive them all, consistently
        mesh.normals.clear();
        weld_equal_positions(mesh);
    }
    if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangles", "at least one triangle");
    return mesh;
}

}  // namespace hexray

#include <stdexcept>

#include "io/mesh_file.h"
#include "io/object_readers.h"
#include "primitives/shapes.h"
#include "primitives/triangle_mesh.h"

namespace hexray {
namespace {

constexpr glm::dvec3 kDefaultColor{0.8, 0.8, 0.8};

int segments_of(const TomlTable& object) {
    const std::int64_t s = object.integer("segments", 32);
    if (s < 3 || s > 4096) object.fail("segments", "is " + std::to_string(s), "an integer from 3 to 4096");
    return static_cast<int>(s);
}

double positive(const TomlTable& object, std::string_view key, double fallback) {
    const double v = object.number(key, fallback);
    if (!(v > 0.0)) object.fail(key, "is " + std::to_string(v), "a positive number");
    return v;
}

MeshData read_shape(const TomlTable& object) {
    const std::string shape = object.string("shape");
    if (shape == "box") {
        object.allow_only({"type", "shape", "size", "color", "transform"});
        const glm::dvec3 size = object.vec3("size", glm::dvec3(1.0));
        if (!(size.x > 0 && size.y > 0 && size.z > 0)) object.fail("size", "has a non-positive edge", "positive sizes");
        return make_box(size);
    }
    if (shape == "sphere") {
        object.allow_only({"type", "shape", "radius", "segments", "color", "transform"});
        return make_sphere(positive(object, "radius", 1.0), segments_of(object));
    }
    if (shape == "plane") {
        object.allow_only({"type", "shape", "size", "color", "transform"});
        const glm::dvec2 size = object.vec2("size", glm::dvec2(1.0));
        if (!(size.x > 0 && size.y > 0)) object.fail("size", "has a non-positive side", "positive sizes");
        return make_plane(size);
    }
    if (shape == "cylinder") {
        object.allow_only({"type", "shape", "radius", "height", "segments", "color", "transform"});
        return make_cylinder(positive(object, "radius", 0.5), positive(object, "height", 1.0), segments_of(object));
    }
    object.fail("shape", "unknown shape '" + shape + "'", "box, sphere, plane or cylinder");
}

std::vector<glm::dvec3> read_points(const TomlTable& object, std::string_view key) {
    const toml::node* node = object.node(key);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (!array) object.fail(key, node ? "is " + describe_type(*node) : "is missing", "an array of [x, y, z]");
    std::vector<glm::dvec3> points;
    for (const toml::node& element : *array) {
        const auto v = object.numbers_of(element, key, 3);
        points.emplace_back(v[0], v[1], v[2]);
    }
    return points;
}

std::vector<std::array<std::uint32_t, 3>> read_triangles(const TomlTable& object, std::size_t vertex_count) {
    constexpr std::string_view key = "triangles";
    const toml::node* node = object.node(key);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (!array) object.fail(key, node ? "is " + describe_type(*node) : "is missing", "an array of [i, j, k]");
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (const toml::node& element : *array) {
        const toml::array* corners = element.as_array();
        if (!corners || corners->size() != 3)
            object.fail_at(element, key, "an entry is not three indices", "[i, j, k] of 0-based vertex indices");
        std::array<std::uint32_t, 3> t{};
        for (std::size_t i = 0; i < 3; ++i) {
            const toml::node& c = *corners->get(i);
            const auto index = c.value<std::int64_t>();
            if (!c.is_integer() || *index < 0 || static_cast<std::uint64_t>(*index) >= vertex_count)
                object.fail_at(c, key, "names no vertex",
                               "an integer from 0 to " + std::to_string(vertex_count - 1));
            t[i] = static_cast<std::uint32_t>(*index);
        }
        triangles.push_back(t);
    }
    return triangles;
}

MeshData read_inline(const TomlTable& object) {
    object.allow_only({"type", "vertices", "triangles", "normals", "color", "transform"});
    MeshData mesh;
    mesh.positions = read_points(object, "vertices");
    if (mesh.positions.empty()) object.fail("vertices", "is empty", "at least one vertex");
    mesh.triangles = read_triangles(object, mesh.positions.size());
    if (mesh.triangles.empty()) object.fail("triangles", "is empty", "at least one [i, j, k]");
    if (object.has("normals")) {
        mesh.normals = read_points(object, "normals");
        if (mesh.normals.size() != mesh.positions.size())
            object.fail("normals", "has " + std::to_string(mesh.normals.size()) + " entries",
                        "one per vertex (" + std::to_string(mesh.positions.size()) + ")");
    }
    return mesh;
}

}  // namespace

std::unique_ptr<Renderable> read_mesh_object(const TomlTable& object, const std::filesystem::path& scene_folder) {
    const int sources = int(object.has("file")) + int(object.has("shape")) + int(object.has("vertices"));
    // No source at all is most often a misspelt one ("files", "shpae"): name it.
    if (sources == 0)
        object.allow_only({"type", "file", "shape", "size", "radius", "height", "segments", "vertices",
                           "triangles", "normals", "color", "transform"});
    if (sources != 1)
        throw InputError(object.location(), object.name() + " names " + std::to_string(sources) + " mesh sources",
                         "exactly one of file, shape or vertices/triangles");
    MeshData mesh;
    if (object.has("file")) {
        object.allow_only({"type", "file", "color", "transform"});
        const auto file = resolve_existing_file(object, "file", scene_folder);
        try {
            mesh = read_mesh(file);
        } catch (const InputError& e) {  // the mesh file's own place, and where the scene names it
            throw InputError(std::string(e.what()) + " (named by " + object.location_of("file").to_string() + ")");
        }
    } else if (object.has("shape")) {
        mesh = read_shape(object);
    } else {
        mesh = read_inline(object);
    }
    const glm::dvec3 color = object.vec3("color", kDefaultColor);
    if (glm::any(glm::lessThan(color, glm::dvec3(0.0)))) object.fail("color", "has a negative component", "components ≥ 0");
    return std::make_unique<TriangleMesh>(mesh, read_transform(object), color);
}

}  // namespace hexray

// [[object]] type = "mesh": an OBJ/PLY file, a built-in shape or inline arrays.

#include <stdexcept>

#include "io/mesh_file.h"
#include "io/object_readers.h"
#include "primitives/shapes.h"
#include "primitives/triangle_mesh.h"

namespace hexray {
namespace {

constexpr glm::dvec3 kDefaultColor{0.8, 0.8, 0.8};
// Every key a mesh knows; which apply depends on the source (read_shape, read_inline).
constexpr std::string_view kMeshKeys[] = {"type",     "file",      "shape",   "size",  "radius",   "height",
                                          "segments", "vertices", "triangles", "normals", "color", "transform"};
// Memory: the text "f 1 2 3\n" is 8 bytes a triangle; assimp's scene and the
// TriangleMesh (positions, normals, indices, per-triangle tables) take a few
// hundred bytes per triangle between them.
constexpr std::uint64_t kMeshBytesPerTriangle = 256;
constexpr std::uint64_t kMeshFileBytesPerTriangle = 8;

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

// A built-in shape's keys; the mesh is made by build(), after the memory check.
struct ShapeParams {
    std::string shape;
    glm::dvec3 size{1.0};  // box; plane: x and z
    double radius = 1.0, height = 1.0;
    int segments = 32;

    MeshData make() const {
        if (shape == "box") return make_box(size);
        if (shape == "sphere") return make_sphere(radius, segments);
        if (shape == "plane") return make_plane({size.x, size.z});
        return make_cylinder(radius, height, segments);
    }
    std::uint64_t triangle_count() const {
        const auto s = static_cast<std::uint64_t>(segments);
        if (shape == "sphere") return s * s;  // segments × segments/2 quads
        if (shape == "cylinder") return 4 * s;
        return 12;
    }
    void print(toml::table& out) const {
        out.insert("shape", shape);
        if (shape == "box") out.insert("size", toml_vec3(size));
        if (shape == "plane") out.insert("size", toml::array{size.x, size.z});
        if (shape == "sphere" || shape == "cylinder") {
            out.insert("radius", radius);
            out.insert("segments", static_cast<std::int64_t>(segments));
        }
        if (shape == "cylinder") out.insert("height", height);
    }
};

ShapeParams read_shape(const TomlTable& object) {
    ShapeParams p;
    p.shape = object.string("shape");
    if (p.shape == "box") {
        object.allow_only({"type", "shape", "size", "color", "transform"});
        p.size = object.vec3("size", glm::dvec3(1.0));
        if (!(p.size.x > 0 && p.size.y > 0 && p.size.z > 0)) object.fail("size", "has a non-positive edge", "positive sizes");
    } else if (p.shape == "sphere") {
        object.allow_only({"type", "shape", "radius", "segments", "color", "transform"});
        p.radius = positive(object, "radius", 1.0);
        p.segments = segments_of(object);
    } else if (p.shape == "plane") {
        object.allow_only({"type", "shape", "size", "color", "transform"});
        const glm::dvec2 size = object.vec2("size", glm::dvec2(1.0));
        if (!(size.x > 0 && size.y > 0)) object.fail("size", "has a non-positive side", "positive sizes");
        p.size = {size.x, 0.0, size.y};
    } else if (p.shape == "cylinder") {
        object.allow_only({"type", "shape", "radius", "height", "segments", "color", "transform"});
        p.radius = positive(object, "radius", 0.5);
        p.height = positive(object, "height", 1.0);
        p.segments = segments_of(object);
    } else {
        object.fail("shape", "unknown shape '" + p.shape + "'", "box, sphere, plane or cylinder");
    }
    return p;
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

// What a mesh is made from; the shapes and inline arrays are small enough to
// make when read, a file is read by build().
class MeshDescription final : public ObjectDescription {
public:
    MeshDescription(const TomlTable& object, const std::filesystem::path& folder) : keys_(object) {
        const int sources = int(object.has("file")) + int(object.has("shape")) + int(object.has("vertices"));
        // No source at all is most often a misspelt one ("files", "shpae"): name it.
        if (sources == 0) object.allow_only(kMeshKeys);
        if (sources != 1)
            throw InputError(object.location(), object.name() + " names " + std::to_string(sources) + " mesh sources",
                             "exactly one of file, shape or vertices/triangles");
        if (object.has("file")) {
            object.allow_only({"type", "file", "color", "transform"});
            file_ = resolve_existing_file(object, "file", folder);
        } else if (object.has("shape")) {
            shape_ = read_shape(object);
        } else {
            mesh_ = read_inline(object);
        }
        color_ = object.vec3("color", kDefaultColor);
        if (glm::any(glm::lessThan(color_, glm::dvec3(0.0))))
            object.fail("color", "has a negative component", "components ≥ 0");
        placement_ = read_transform(object);
    }

    void estimate_memory(MemoryEstimate& estimate) const override {
        std::uint64_t triangles = shape_ ? shape_->triangle_count() : mesh_.triangles.size();
        if (file_) {
            estimate.add("mesh file " + file_->string(), size_of_file(*file_));
            triangles = size_of_file(*file_) / kMeshFileBytesPerTriangle;
        }
        estimate.add("mesh triangles", saturating_multiply(triangles, kMeshBytesPerTriangle));
    }

    void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>&) const override {
        MeshData mesh = shape_ ? shape_->make() : mesh_;
        if (file_) {
            try {
                mesh = read_mesh(*file_);
            } catch (const InputError& e) {  // the mesh file's own place, and where the scene names it
                throw InputError(std::string(e.what()) + " (named by " + keys_.location_of("file").to_string() + ")");
            }
        }
        objects.push_back(std::make_unique<TriangleMesh>(mesh, placement_, color_));
    }

    toml::table to_toml() const override {
        toml::table out{{"type", "mesh"}, {"color", toml_vec3(color_)}};
        if (file_) out.insert("file", file_->string());
        else if (shape_) shape_->print(out);
        else print_inline(out);
        print_transform(keys_, out);
        return out;
    }

private:
    void print_inline(toml::table& out) const {
        toml::array vertices, triangles, normals;
        for (const glm::dvec3& p : mesh_.positions) vertices.push_back(toml_vec3(p));
        for (const auto& t : mesh_.triangles)
            triangles.push_back(toml::array{std::int64_t{t[0]}, std::int64_t{t[1]}, std::int64_t{t[2]}});
        for (const glm::dvec3& n : mesh_.normals) normals.push_back(toml_vec3(n));
        out.insert("vertices", std::move(vertices));
        out.insert("triangles", std::move(triangles));
        if (!mesh_.normals.empty()) out.insert("normals", std::move(normals));
    }

    TomlTable keys_;
    std::optional<std::filesystem::path> file_;
    std::optional<ShapeParams> shape_;
    MeshData mesh_;  // the inline arrays
    glm::dvec3 color_;
    Transform placement_;
};

}  // namespace

std::unique_ptr<ObjectDescription> parse_mesh_object(const TomlTable& object, const std::filesystem::path& scene_folder) {
    return std::make_unique<MeshDescription>(object, scene_folder);
}

}  // namespace hexray

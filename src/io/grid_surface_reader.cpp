// [[object]] type = "grid_surface": faces of a structured grid (any source
// curvilinear_volume takes, io/grid_source_reader.h) picked by index,
// coloured by a field through a transfer function or with one colour.
//
// `surface` is a string or an array of strings, each a comma-separated list
// of AXIS=SPEC terms (AXIS i, j or k): exactly one term is a single node
// index, the plane ("k=0", "i=max"); the others are inclusive node ranges
// LO:HI on the plane's axes, either end an index or "max", an empty end
// the axis's end ("k=0,i=0:20", "j=max,i=:max"). Indices count from 0.
//
// `legend = true | { position, size, title }` (with `field` only) draws the
// field's colour bar on a panel of its own, on the left by default.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "io/grid_source_reader.h"
#include "io/object_readers.h"
#include "primitives/grid_surface.h"

namespace hexray {
namespace {

constexpr std::string_view kKindKeys[] = {"type", "surface", "field", "transfer", "color", "legend", "transform"};
constexpr glm::dvec3 kDefaultColor{0.8, 0.8, 0.8};
constexpr std::string_view kSurfaceExpected =
    "\"k=0\", \"i=max\" or \"k=0,i=0:20\": one axis at one node index, optional LO:HI ranges on the others";

// A node index as written: a number, or nullopt for "max" (the last node).
using NodeIndex = std::optional<std::size_t>;

struct FaceSpec {
    int axis = -1;
    NodeIndex plane;
    std::array<std::pair<NodeIndex, NodeIndex>, 3> ranges{};  // default: 0 to max
    std::string text;

    GridFaceRange resolve(const GridDims& dims) const {
        const std::size_t last[3] = {dims.nx - 1, dims.ny - 1, dims.nz - 1};
        GridFaceRange face;
        face.axis = axis;
        for (int a = 0; a < 3; ++a) {
            const auto [lo, hi] = a == axis ? std::pair{plane, plane} : ranges[a];
            face.lo[a] = lo.value_or(last[a]);
            face.hi[a] = hi.value_or(last[a]);
        }
        return face;
    }
};

std::optional<NodeIndex> parse_index(std::string_view text, bool empty_is_max, bool empty_is_zero) {
    if (text.empty()) {
        if (empty_is_max) return NodeIndex{};
        if (empty_is_zero) return NodeIndex{0};
        return std::nullopt;
    }
    if (text == "max") return NodeIndex{};
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return NodeIndex{value};
}

std::optional<FaceSpec> parse_face(std::string_view text) {
    FaceSpec spec;
    spec.text = std::string(text);
    for (auto& r : spec.ranges) r = {NodeIndex{0}, NodeIndex{}};
    bool seen[3] = {false, false, false};
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        std::string_view term = text.substr(start, comma - start);
        while (!term.empty() && term.front() == ' ') term.remove_prefix(1);
        while (!term.empty() && term.back() == ' ') term.remove_suffix(1);
        start = comma + 1;
        if (term.size() < 2 || term[1] != '=' || std::string_view("ijk").find(term[0]) == std::string_view::npos)
            return std::nullopt;
        const int a = static_cast<int>(std::string_view("ijk").find(term[0]));
        if (seen[a]) return std::nullopt;
        seen[a] = true;
        const std::string_view value = term.substr(2);
        const std::size_t colon = value.find(':');
        if (colon == std::string_view::npos) {
            const auto index = parse_index(value, false, false);
            if (!index || spec.axis >= 0) return std::nullopt;  // one plane only
            spec.axis = a;
            spec.plane = *index;
            continue;
        }
        const auto lo = parse_index(value.substr(0, colon), false, true);
        const auto hi = parse_index(value.substr(colon + 1), true, false);
        if (!lo || !hi) return std::nullopt;
        spec.ranges[a] = {*lo, *hi};
    }
    if (spec.axis < 0) return std::nullopt;
    return spec;
}

std::vector<FaceSpec> read_faces(const TomlTable& object) {
    const toml::node* node = object.node("surface");
    if (!node) object.fail("surface", "is missing", std::string(kSurfaceExpected));
    std::vector<const toml::node*> entries;
    if (const toml::array* array = node->as_array())
        for (const toml::node& e : *array) entries.push_back(&e);
    else
        entries.push_back(node);
    if (entries.empty()) object.fail("surface", "is empty", std::string(kSurfaceExpected));
    std::vector<FaceSpec> faces;
    for (const toml::node* e : entries) {
        const auto text = e->value<std::string>();
        const auto face = text && e->is_string() ? parse_face(*text) : std::nullopt;
        if (!face)
            object.fail_at(*e, "surface", text ? "'" + *text + "' picks no face" : "is " + describe_type(*e),
                           std::string(kSurfaceExpected));
        faces.push_back(*face);
    }
    return faces;
}

std::pair<double, double> range_over(const std::vector<const std::vector<float>*>& fields,
                                     const std::vector<GridSurfaceGeometry>& surfaces) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t s = 0; s < surfaces.size(); ++s)
        for (const std::array<std::uint32_t, 3>& t : surfaces[s].mesh.triangles)
            for (std::uint32_t v : t) {
                const double value = (*fields[s])[surfaces[s].nodes[v]];
                lo = std::min(lo, value);
                hi = std::max(hi, value);
            }
    return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0};
}

class GridSurfaceDescription final : public ObjectDescription {
public:
    GridSurfaceDescription(const TomlTable& object, const std::filesystem::path& folder)
        : keys_(object), source_(object, folder, kKindKeys) {
        faces_ = read_faces(object);
        if (object.has("field")) field_ = object.string("field");
        if (object.has("field") && object.has("color"))
            throw InputError(object.location_of("color"), object.name() + " has both 'field' and 'color'",
                             "field (coloured through transfer) or color (one colour)");
        if (!object.has("field") && object.has("transfer"))
            object.fail("transfer", "colours a field", "field = \"NAME\" with a transfer function");
        color_ = object.vec3("color", kDefaultColor);
        if (glm::any(glm::lessThan(color_, glm::dvec3(0.0))))
            object.fail("color", "has a negative component", "components ≥ 0");
        transfer_ = read_transfer(object, "transfer", folder);
        placement_ = read_transform(object);
        read_legend(object);
    }

    // The grid and the field derived on it; the surface itself is a plane of
    // nodes, a small part beside them (counted as a mesh of every node).
    void estimate_memory(MemoryEstimate& estimate) const override {
        const std::uint64_t nodes = source_.estimate_memory(estimate);
        estimate.add("fields", saturating_multiply(nodes, 2 * kFieldBytesPerNode));
    }

    void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>& warnings) const override;

    toml::table to_toml() const override {
        toml::table out{{"type", "grid_surface"}};
        source_.print(out);
        toml::array faces;
        for (const FaceSpec& f : faces_) faces.push_back(f.text);
        out.insert("surface", std::move(faces));
        if (field_) out.insert("field", *field_);
        if (field_) out.insert("transfer", transfer_.keys);
        else out.insert("color", toml_vec3(color_));
        if (legend_)
            out.insert("legend", toml::table{{"position", legend_->position}, {"size", legend_->size},
                                             {"title", legend_->title}});
        print_transform(keys_, out);
        return out;
    }

    std::optional<ObjectLegend> legend() const override { return legend_; }

private:
    void read_legend(const TomlTable& object) {
        ObjectLegend legend;
        if (!read_legend_key(object, legend.title, legend.position, legend.size)) return;
        if (!field_) object.fail("legend", "shows a field's colours", "field = \"NAME\" beside it");
        legend.where = object.location_of("legend");
        legend_ = std::move(legend);
    }

    TomlTable keys_;
    GridSourceDescription source_;
    std::vector<FaceSpec> faces_;
    std::optional<std::string> field_;
    glm::dvec3 color_;
    TransferDescription transfer_;
    Transform placement_;
    std::optional<ObjectLegend> legend_;
};

void GridSurfaceDescription::build(std::vector<std::unique_ptr<Renderable>>& objects,
                                         std::vector<std::string>& warnings) const {
    GridSourceDescription::Loaded loaded = source_.load();
    std::vector<GridSurfaceGeometry> surfaces;
    std::vector<const std::vector<float>*> fields;
    for (std::size_t b = 0; b < loaded.blocks.size(); ++b) {
        if (!source_.selects(b)) continue;
        CurvilinearGrid& grid = loaded.blocks[b];
        const std::vector<float>* field = nullptr;
        if (field_) {
            source_.provide_field("field", *field_, grid, loaded.solutions.empty() ? nullptr : &loaded.solutions[b],
                                  warnings);
            field = &grid.field(*field_).values;
        }
        std::vector<GridFaceRange> ranges;
        for (const FaceSpec& f : faces_) ranges.push_back(f.resolve(grid.dims()));
        try {
            surfaces.push_back(grid_surface_geometry(grid, ranges, field));
        } catch (const std::invalid_argument& e) {
            keys_.fail("surface", "block " + std::to_string(b) + ": " + e.what());
        }
        fields.push_back(field);
    }
    const auto [lo, hi] = field_ ? range_over(fields, surfaces) : std::pair{0.0, 1.0};
    const TransferFunction transfer = transfer_.build(lo, hi);
    std::size_t triangles = 0;
    for (std::size_t s = 0; s < surfaces.size(); ++s) {
        std::vector<glm::dvec3> colors(surfaces[s].nodes.size(), color_);
        if (field_)
            for (std::size_t v = 0; v < colors.size(); ++v) colors[v] = transfer.color((*fields[s])[surfaces[s].nodes[v]]);
        triangles += surfaces[s].mesh.triangles.size();
        std::optional<SurfaceColours> meaning;
        if (field_) meaning = SurfaceColours{transfer, *field_};
        objects.push_back(std::make_unique<GridSurface>(surfaces[s], placement_, std::move(colors), std::move(meaning)));
    }
    if (triangles == 0)
        keys_.fail("surface", "has no face to draw: every quad it picks touches a blanked or invalid node",
                   "faces with 4 valid corners");
}

}  // namespace

std::unique_ptr<ObjectDescription> parse_grid_surface_object(const TomlTable& object,
                                                             const std::filesystem::path& scene_folder) {
    return std::make_unique<GridSurfaceDescription>(object, scene_folder);
}

}  // namespace hexray

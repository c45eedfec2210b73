// [[object]] type = "curvilinear_volume": PLOT3D grid (+ Q solution) files, a
// VTK structured grid, or a generated grid. A multi-block grid becomes one
// volume per block (or the one `block` names).

#include <algorithm>
#include <limits>

#include "io/grid_source_reader.h"
#include "io/object_readers.h"
#include "primitives/curvilinear_volume.h"

namespace hexray {
namespace {

CurvilinearVolumeSettings read_settings(const TomlTable& object) {
    CurvilinearVolumeSettings s;
    const std::string method = object.string("interpolation", "isoparametric");
    const auto parsed = parse_interpolation(method);
    if (!parsed)
        object.fail("interpolation", "is '" + method + "'",
                    "\"nearest\", \"trilinear\", \"inverse_distance\" or \"isoparametric\"");
    s.interpolation = *parsed;
    const std::string strategy = object.string("strategy", "walk");
    if (strategy != "walk" && strategy != "scanline") object.fail("strategy", "is '" + strategy + "'", "\"walk\" or \"scanline\"");
    s.strategy = strategy == "walk" ? CellStrategy::walk : CellStrategy::scanline;
    s.step = object.number("step", 0.0);
    if (object.has("step") && !(s.step > 0.0)) object.fail("step", "is not positive", "a positive length");
    return s;
}

// A field's range over the valid nodes of every block drawn: one colour
// means one value across a multi-block grid.
struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    void add(const CurvilinearGrid& grid, const NamedField& field) {
        for (std::size_t n = 0; n < field.values.size(); ++n)
            if (grid.is_valid(n) && std::isfinite(field.values[n])) {
                lo = std::min(lo, static_cast<double>(field.values[n]));
                hi = std::max(hi, static_cast<double>(field.values[n]));
            }
    }
    std::pair<double, double> or_unit() const { return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0}; }
};

CurvilinearGrid placed(CurvilinearGrid grid, const Transform& placement) {
    if (placement.matrix() == glm::dmat4(1.0)) return grid;
    std::vector<glm::dvec3> points;
    points.reserve(grid.node_count());
    for (const auto& p : grid.points()) points.push_back(placement.point(p));
    CurvilinearGrid moved(grid.dims(), std::move(points));
    if (!grid.iblank().empty()) moved.set_iblank(grid.iblank());
    for (std::size_t n = 0; n < grid.node_count(); ++n)
        if (!grid.is_valid(n)) moved.set_valid(n, false);
    for (const auto& f : grid.fields()) moved.add_field(f.name, f.values);
    return moved;
}

// The kind's own keys; the grid source's are io/grid_source_reader.h's.
std::vector<std::string_view> kind_keys() {
    std::vector<std::string_view> keys{"type", "field", "color_field", "interpolation", "strategy", "step", "transform"};
    const auto style = volume_style_keys();
    keys.insert(keys.end(), style.begin(), style.end());
    return keys;
}

class CurvilinearVolumeDescription final : public ObjectDescription {
public:
    CurvilinearVolumeDescription(const TomlTable& object, const std::filesystem::path& folder)
        : keys_(object), source_(object, folder, kind_keys()) {
        field_ = object.has("field") ? std::optional(object.string("field")) : source_.default_field();
        color_field_ = object.string("color_field", "");
        settings_ = read_settings(object);
        placement_ = read_transform(object);
        style_ = read_volume_style(object, folder);
    }

    // The grid, its fields, a placed copy when it has a transform, and
    // CurvilinearVolume's per-cell tables.
    void estimate_memory(MemoryEstimate& estimate) const override {
        const std::uint64_t nodes = source_.estimate_memory(estimate);
        const std::uint64_t fields = 2 + (color_field_.empty() ? 0 : 1);  // the grid's own, field, color_field
        estimate.add("fields", saturating_multiply(nodes, fields * kFieldBytesPerNode));
        if (placement_.matrix() != glm::dmat4(1.0))
            estimate.add("placed copy", saturating_multiply(nodes, kGridBytesPerNode + fields * kFieldBytesPerNode));
        estimate.add("per-cell tables", saturating_multiply(nodes, CurvilinearVolume::table_bytes_per_cell()));
    }

    void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>& warnings) const override;

    toml::table to_toml() const override {
        toml::table out{{"type", "curvilinear_volume"}};
        source_.print(out);
        if (field_) out.insert("field", *field_);
        if (!color_field_.empty()) out.insert("color_field", color_field_);
        out.insert("interpolation", std::string(to_string(settings_.interpolation)));
        out.insert("strategy", settings_.strategy == CellStrategy::walk ? "walk" : "scanline");
        if (settings_.step > 0.0) out.insert("step", settings_.step);
        print_transform(keys_, out);
        style_.print(out);
        return out;
    }

private:
    TomlTable keys_;
    GridSourceDescription source_;
    std::optional<std::string> field_;  // none: the VTK grid's first field
    std::string color_field_;
    CurvilinearVolumeSettings settings_;
    Transform placement_;
    VolumeStyleDescription style_;
};

void CurvilinearVolumeDescription::build(std::vector<std::unique_ptr<Renderable>>& objects,
                                         std::vector<std::string>& warnings) const {
    GridSourceDescription::Loaded loaded = source_.load();
    CurvilinearVolumeSettings settings = settings_;
    std::vector<std::size_t> chosen;
    Range field_range, color_range;
    for (std::size_t b = 0; b < loaded.blocks.size(); ++b) {
        if (!source_.selects(b)) continue;
        CurvilinearGrid& grid = loaded.blocks[b];
        const FlowSolution* solution = loaded.solutions.empty() ? nullptr : &loaded.solutions[b];
        settings.field = field_.value_or(grid.fields().empty() ? "density" : grid.fields().front().name);
        settings.color_field = color_field_;
        source_.provide_field("field", settings.field, grid, solution, warnings);
        source_.provide_field("color_field", settings.color_field, grid, solution, warnings);
        field_range.add(grid, grid.field(settings.field));
        if (!color_field_.empty()) color_range.add(grid, grid.field(color_field_));
        chosen.push_back(b);
    }
    StyleFields fields{settings.field, field_range.or_unit().first, field_range.or_unit().second, color_field_,
                       color_range.or_unit().first, color_range.or_unit().second};
    const VolumeStyle style = style_.build(fields);
    std::vector<std::unique_ptr<CurvilinearVolume>> volumes;
    std::size_t usable_cells = 0;
    for (std::size_t b : chosen) {
        auto shared = std::make_shared<const CurvilinearGrid>(placed(std::move(loaded.blocks[b]), placement_));
        auto volume = std::make_unique<CurvilinearVolume>(shared, settings, style);
        usable_cells += volume->usable_cell_count();
        // The blocks of one grid are one volume group: the ray integrator
        // keeps one isosurface state for them all, so a crossing between
        // two blocks is found.
        if (!volumes.empty()) volume->set_volume_group(volumes.front()->volume_group());
        volumes.push_back(std::move(volume));
    }
    // A block may be blanked whole (overset grids do that); a grid with
    // nothing left to draw is a mistake worth stopping for.
    if (usable_cells == 0)
        keys_.fail(source_.grid_key(),
                   "has no cell to draw: every cell touches a blanked node, a non-finite coordinate or a "
                   "non-finite value of '" + settings.field + "'",
                   "at least one cell whose 8 corners are valid");
    for (auto& volume : volumes) objects.push_back(std::move(volume));
}

}  // namespace

std::unique_ptr<ObjectDescription> parse_curvilinear_volume_object(const TomlTable& object,
                                                                   const std::filesystem::path& scene_folder) {
    return std::make_unique<CurvilinearVolumeDescription>(object, scene_folder);
}

}  // namespace hexray

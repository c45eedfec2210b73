// [[object]] type = "curvilinear_volume": PLOT3D grid (+ Q solution) files, a
// VTK structured grid, or a generated grid. A multi-block grid becomes one
// volume per block (or the one `block` names).

#include <algorithm>
#include <limits>
#include <optional>

#include "grid/curvilinear_generators.h"
#include "grid/derived_fields.h"
#include "io/object_readers.h"
#include "io/plot3d_file.h"
#include "io/structured_grid_file.h"
#include "primitives/curvilinear_volume.h"

namespace hexray {
namespace {

constexpr std::string_view kGeneratePrefix = "generate:";

std::vector<std::string_view> allowed_keys() {
    std::vector<std::string_view> keys{"type", "grid", "solution", "source", "dims", "block", "field", "color_field",
                                       "interpolation", "strategy", "step", "gamma", "gas_constant", "byte_order",
                                       "record_markers", "precision", "iblank", "multi_block", "transform"};
    const auto style = volume_style_keys();
    keys.insert(keys.end(), style.begin(), style.end());
    return keys;
}

Plot3dOverrides read_overrides(const TomlTable& object) {
    Plot3dOverrides o;
    if (object.has("byte_order")) {
        const std::string order = object.string("byte_order");
        if (order != "little" && order != "big") object.fail("byte_order", "is '" + order + "'", "\"little\" or \"big\"");
        o.byte_order = order == "big" ? ByteOrder::Big : ByteOrder::Little;
    }
    if (object.has("precision")) {
        const std::string p = object.string("precision");
        if (p != "float32" && p != "float64") object.fail("precision", "is '" + p + "'", "\"float32\" or \"float64\"");
        o.precision = p == "float64" ? Plot3dPrecision::float64 : Plot3dPrecision::float32;
    }
    if (object.has("record_markers")) o.record_markers = object.boolean("record_markers", false);
    if (object.has("iblank")) o.iblank = object.boolean("iblank", false);
    if (object.has("multi_block")) o.multi_block = object.boolean("multi_block", false);
    return o;
}

struct LoadedGrids {
    std::vector<CurvilinearGrid> blocks;
    std::vector<FlowSolution> solutions;  // empty, or one per block
};

LoadedGrids generate(const TomlTable& object) {
    const std::string source = object.string("source");
    if (!source.starts_with(kGeneratePrefix))
        object.fail("source", "is '" + source + "'", "\"generate:NAME\", NAME a curvilinear generator");
    CurvilinearRequest request{source.substr(kGeneratePrefix.size()), std::nullopt};
    if (object.has("dims")) request.dims = read_grid_dims(object, "dims");
    try {
        GeneratedCurvilinear made = make_curvilinear(request);
        LoadedGrids out;
        out.blocks.push_back(std::move(made.grid));
        if (made.solution) out.solutions.push_back(std::move(*made.solution));
        return out;
    } catch (const std::invalid_argument& e) {
        object.fail("source", e.what());
    }
}

LoadedGrids load(const TomlTable& object, const std::filesystem::path& folder) {
    if (object.has("grid") == object.has("source"))
        throw InputError(object.location(), object.name() + " needs exactly one of 'grid' and 'source'",
                         "grid = \"fin.xyz\" or source = \"generate:NAME\"");
    if (object.has("source")) return generate(object);
    const auto grid_path = resolve_existing_file(object, "grid", folder);
    const std::string ext = grid_path.extension().string();
    if (ext == ".vtk" || ext == ".vts") return {read_structured_grid(grid_path), {}};
    const Plot3dOverrides overrides = read_overrides(object);
    LoadedGrids out{read_plot3d_grid(grid_path, overrides).blocks, {}};
    if (object.has("solution")) {
        std::vector<GridDims> dims;
        for (const auto& b : out.blocks) dims.push_back(b.dims());
        out.solutions = read_plot3d_solution(resolve_existing_file(object, "solution", folder), dims, overrides).blocks;
    }
    return out;
}

// The named field on the grid: its own, or derived from the solution (only
// the fields a scene names are derived).
void provide_field(const TomlTable& object, std::string_view key, const std::string& name, CurvilinearGrid& grid,
                   const FlowSolution* solution, const GasConstants& gas) {
    if (name.empty() || grid.has_field(name)) return;
    if (!is_derived_field(name)) {
        std::string known;
        for (const auto& f : grid.fields()) known += f.name + ", ";
        for (const auto& d : derived_field_names()) known += d + ", ";
        object.fail(key, "names no field: '" + name + "'", "one of: " + known.substr(0, known.size() - 2));
    }
    if (!solution) object.fail(key, "'" + name + "' is derived from a flow solution", "solution = \"flow.q\"");
    grid.add_field(name, derive_field(name, grid, *solution, gas));
}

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

// The field's range over the grid's valid nodes; none where no value is finite.
std::optional<std::pair<double, double>> valid_range(const CurvilinearGrid& grid, const NamedField& field) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t n = 0; n < field.values.size(); ++n)
        if (grid.is_valid(n) && std::isfinite(field.values[n])) {
            lo = std::min(lo, static_cast<double>(field.values[n]));
            hi = std::max(hi, static_cast<double>(field.values[n]));
        }
    if (!(lo <= hi)) return std::nullopt;
    return std::pair{lo, hi};
}

// The union of ranges, over the blocks.
struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    void add(const std::optional<std::pair<double, double>>& r) {
        if (r) lo = std::min(lo, r->first), hi = std::max(hi, r->second);
    }
    double lo_or(double fallback) const { return lo <= hi ? lo : fallback; }
    double hi_or(double fallback) const { return lo <= hi ? hi : fallback; }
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

}  // namespace

std::vector<std::unique_ptr<Renderable>> read_curvilinear_volume_objects(const TomlTable& object,
                                                                         const std::filesystem::path& scene_folder) {
    object.allow_only(allowed_keys());
    LoadedGrids loaded = load(object, scene_folder);
    const GasConstants gas{object.number("gamma", 1.4), object.number("gas_constant", 1.0)};
    if (!(gas.gamma > 1.0)) object.fail("gamma", "is not above 1", "a ratio of specific heats > 1");
    const std::int64_t only = object.integer("block", -1);
    if (only >= static_cast<std::int64_t>(loaded.blocks.size()) || only < -1)
        object.fail("block", "is " + std::to_string(only), "a block index below " + std::to_string(loaded.blocks.size()));
    CurvilinearVolumeSettings settings = read_settings(object);
    const Transform placement = read_transform(object);
    std::vector<std::size_t> chosen;
    for (std::size_t b = 0; b < loaded.blocks.size(); ++b)
        if (only < 0 || static_cast<std::size_t>(only) == b) chosen.push_back(b);
    const bool has_own_field = !loaded.blocks.empty() && !loaded.blocks.front().fields().empty();
    settings.field = object.string("field", has_own_field ? loaded.blocks.front().fields().front().name : "density");
    settings.color_field = object.string("color_field", "");
    // One default range for every block rendered, so one colour means one
    // value across the grid (and the legend shows the whole grid's range).
    Range field_range, color_range;
    for (std::size_t b : chosen) {
        CurvilinearGrid& grid = loaded.blocks[b];
        const FlowSolution* solution = loaded.solutions.empty() ? nullptr : &loaded.solutions[b];
        provide_field(object, "field", settings.field, grid, solution, gas);
        provide_field(object, "color_field", settings.color_field, grid, solution, gas);
        field_range.add(valid_range(grid, grid.field(settings.field)));
        if (!settings.color_field.empty()) color_range.add(valid_range(grid, grid.field(settings.color_field)));
    }
    StyleFields fields{settings.field, field_range.lo_or(0.0), field_range.hi_or(1.0), settings.color_field,
                       color_range.lo_or(0.0), color_range.hi_or(1.0)};
    const VolumeStyle style = read_volume_style(object, fields, scene_folder);
    std::vector<std::unique_ptr<Renderable>> volumes;
    std::size_t usable_cells = 0;
    for (std::size_t b : chosen) {
        auto shared = std::make_shared<const CurvilinearGrid>(placed(std::move(loaded.blocks[b]), placement));
        auto volume = std::make_unique<CurvilinearVolume>(shared, settings, style);
        usable_cells += volume->usable_cell_count();
        // The blocks of one grid are one volume group: the ray integrator
        // keeps one isosurface state for them all, so a crossing between
        // two blocks is found.
        if (!volumes.empty()) volume->set_volume_group(static_cast<const CurvilinearVolume&>(*volumes.front()).volume_group());
        volumes.push_back(std::move(volume));
    }
    // A block may be blanked whole (overset grids do that); a grid with
    // nothing left to draw is a mistake worth stopping for.
    if (usable_cells == 0)
        object.fail(object.has("grid") ? "grid" : "source",
                    "has no cell to draw: every cell touches a blanked node, a non-finite coordinate or a "
                    "non-finite value of '" + settings.field + "'",
                    "at least one cell whose 8 corners are valid");
    return volumes;
}

}  // namespace hexray

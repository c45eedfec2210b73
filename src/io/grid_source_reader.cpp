#include "io/grid_source_reader.h"

#include <algorithm>

#include "io/object_readers.h"
#include "io/structured_grid_file.h"

namespace hexray {
namespace {

using Kind = GridSourceDescription::Kind;

constexpr std::string_view kEverySourceKeys[] = {"block"};
constexpr std::string_view kPlot3dKeys[] = {"grid",      "solution", "byte_order",  "record_markers", "precision",
                                            "iblank",    "multi_block", "gamma",    "gas_constant"};
constexpr std::string_view kVtkKeys[] = {"grid"};
constexpr std::string_view kGeneratedKeys[] = {"source", "dims", "gamma", "gas_constant"};

void add_keys(std::vector<std::string_view>& keys, std::span<const std::string_view> more) {
    for (std::string_view k : more)
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
}

std::vector<std::string_view> keys_for(std::span<const std::string_view> kind_keys, std::optional<Kind> source) {
    std::vector<std::string_view> keys(kind_keys.begin(), kind_keys.end());
    add_keys(keys, kEverySourceKeys);
    if (!source || *source == Kind::plot3d) add_keys(keys, kPlot3dKeys);
    if (!source || *source == Kind::vtk) add_keys(keys, kVtkKeys);
    if (!source || *source == Kind::generated) add_keys(keys, kGeneratedKeys);
    return keys;
}

std::string_view source_name(Kind source) {
    if (source == Kind::plot3d) return "a PLOT3D grid";
    if (source == Kind::vtk) return "a VTK structured grid (.vts, .vtk), which holds its own fields";
    return "a generated grid";
}

bool is_vtk_grid(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    return ext == ".vtk" || ext == ".vts";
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

CurvilinearRequest read_request(const TomlTable& object) {
    const std::string source = object.string("source");
    const auto name = generator_name(source);
    if (!name) object.fail("source", "is '" + source + "'", "\"generate:NAME\", NAME a curvilinear generator");
    CurvilinearRequest request{*name, std::nullopt};
    try {
        const CurvilinearGeneratorInfo& info = curvilinear_generator(*name);
        request.dims = object.has("dims") ? read_grid_dims(object, "dims") : info.default_dims;
        const GridDims& d = *request.dims;
        // The generator's own message for sizes it refuses, without making the grid here.
        if (d.nx < info.min_dims.nx || d.ny < info.min_dims.ny || d.nz < info.min_dims.nz ||
            node_count(d) > kMaxGeneratedNodes)
            make_curvilinear(request);
    } catch (const std::invalid_argument& e) {
        object.fail("source", e.what());
    }
    return request;
}

}  // namespace

GridSourceDescription::GridSourceDescription(const TomlTable& object, const std::filesystem::path& folder,
                                             std::span<const std::string_view> kind_keys)
    : keys_(object) {
    if (object.has("grid") == object.has("source"))
        throw InputError(object.location(), object.name() + " needs exactly one of 'grid' and 'source'",
                         "grid = \"fin.xyz\" or source = \"generate:NAME\"");
    if (object.has("source")) {
        kind_ = Kind::generated;
    } else {
        grid_ = resolve_existing_file(object, "grid", folder);
        kind_ = is_vtk_grid(*grid_) ? Kind::vtk : Kind::plot3d;
    }
    check_keys(object, keys_for(kind_keys, kind_), keys_for(kind_keys, std::nullopt), source_name(kind_));
    if (kind_ == Kind::generated) request_ = read_request(object);
    if (kind_ == Kind::plot3d) {
        layout_ = read_overrides(object);
        if (object.has("solution")) solution_ = resolve_existing_file(object, "solution", folder);
    }
    gas_ = {object.number("gamma", 1.4), object.number("gas_constant", 1.0)};
    if (!(gas_.gamma > 1.0)) object.fail("gamma", "is not above 1", "a ratio of specific heats > 1");
    block_ = object.integer("block", -1);
    if (block_ < -1) object.fail("block", "is " + std::to_string(block_), "a block index from 0");
}

GridSourceDescription::Loaded GridSourceDescription::load() const {
    Loaded out;
    if (request_) {
        try {
            GeneratedCurvilinear made = make_curvilinear(*request_);
            out.blocks.push_back(std::move(made.grid));
            if (made.solution) out.solutions.push_back(std::move(*made.solution));
        } catch (const std::invalid_argument& e) {
            keys_.fail("source", e.what());
        }
    } else if (kind_ == Kind::vtk) {
        out.blocks = read_structured_grid(*grid_);
    } else {
        out.blocks = read_plot3d_grid(*grid_, layout_).blocks;
        if (solution_) {
            std::vector<GridDims> dims;
            for (const auto& b : out.blocks) dims.push_back(b.dims());
            out.solutions = read_plot3d_solution(*solution_, dims, layout_).blocks;
        }
    }
    if (block_ >= static_cast<std::int64_t>(out.blocks.size()))
        keys_.fail("block", "is " + std::to_string(block_), "a block index below " + std::to_string(out.blocks.size()));
    return out;
}

std::uint64_t GridSourceDescription::estimate_memory(MemoryEstimate& estimate) const {
    if (request_) {
        const std::uint64_t nodes = node_count(*request_->dims);
        estimate.add("generated grid " + request_->name, saturating_multiply(nodes, kGridBytesPerNode + kSolutionBytesPerNode));
        return nodes;
    }
    add_grid_file(estimate, *grid_);
    if (solution_) add_solution_file(estimate, *solution_);
    return grid_file_nodes(*grid_);
}

void GridSourceDescription::print(toml::table& out) const {
    if (grid_) out.insert("grid", grid_->string());
    if (solution_) out.insert("solution", solution_->string());
    if (request_) {
        out.insert("source", std::string(kGeneratePrefix) + request_->name);
        out.insert("dims", toml_dims(*request_->dims));
    }
    if (kind_ != Kind::vtk) {
        out.insert("gamma", gas_.gamma);
        out.insert("gas_constant", gas_.gas_constant);
    }
    if (block_ >= 0) out.insert("block", block_);
    for (std::string_view key : {"byte_order", "record_markers", "precision", "iblank", "multi_block"})
        if (const toml::node* n = keys_.node(key)) out.insert(key, *n);  // fixed; else detected
}

std::optional<std::string> GridSourceDescription::default_field() const {
    if (kind_ == Kind::generated) return "value";
    if (kind_ == Kind::plot3d) return "density";
    return std::nullopt;  // the VTK file's first field
}

// The named field on the grid: its own, or derived from the solution (only
// the fields a scene names are derived).
void GridSourceDescription::provide_field(std::string_view key, const std::string& name, CurvilinearGrid& grid,
                                          const FlowSolution* solution, std::vector<std::string>& warnings) const {
    const TomlTable& object = keys_;
    if (name.empty() || grid.has_field(name)) return;
    if (!is_derived_field(name)) {
        std::string known;
        for (const auto& f : grid.fields()) known += f.name + ", ";
        for (const auto& d : derived_field_names()) known += d + ", ";
        object.fail(key, "names no field: '" + name + "'", "one of: " + known.substr(0, known.size() - 2));
    }
    if (!solution) object.fail(key, "'" + name + "' is derived from a flow solution", "solution = \"flow.q\"");
    std::vector<float> values = derive_field(name, grid, *solution, gas_);
    const DerivedFieldNotes notes = examine_derived_field(name, grid, *solution, values);
    if (notes.valid_nodes > 0 && notes.undefined_nodes == notes.valid_nodes)
        object.fail(key, "field '" + name + "' is undefined at every node: " + notes.why_undefined,
                    "a field the solution defines, or a solution with positive internal energy");
    for (const std::string& w : notes.warnings)
        warnings.push_back(object.location_of(key).to_string() + ": " + w);
    grid.add_field(name, std::move(values));
}


}  // namespace hexray

#include "app/info_command.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/file_extension.h"
#include "app/memory_budget.h"
#include "core/error.h"
#include "io/structured_grid_file.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order the shape lists them

// A value that was a float32 in the file, written with the fewest digits
// that give that float back (0.1926, not 0.19259999692440033).
Json float32_number(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, static_cast<float>(value)).ptr;
    *end = '\0';
    return Json(std::strtod(text, nullptr));
}


Json coordinate(double value, const Plot3dFormat& format) {
    const bool stored_as_float = !format.ascii && format.precision == Plot3dPrecision::float32;
    return stored_as_float ? float32_number(value) : Json(value);
}

Json format_json(const Plot3dFormat& f) {
    return Json{{"byte_order", f.byte_order == ByteOrder::Big ? "big" : "little"},
                {"record_markers", f.record_markers},
                {"precision", f.precision == Plot3dPrecision::float64 ? "float64" : "float32"},
                {"iblank", f.iblank},
                {"ascii", f.ascii},
                {"blocks", f.blocks},
                {"multi_block", f.multi_block}};
}

Json edges_json(const EdgeLengthStats& e) {
    return Json{{"min", e.min}, {"min_nonzero", e.min_nonzero}, {"max", e.max}, {"zero_count", e.zero_count}};
}

Json cells_json(const CellClassification& c) {
    return Json{{"total", c.total},
                {"degenerate", c.degenerate},
                {"inverted", c.inverted},
                {"nonplanar_faces", c.nonplanar_faces},
                {"nonconvex", c.nonconvex},
                {"touches_invalid", c.touches_invalid},
                {"handedness", c.handedness == Handedness::left ? "left" : "right"}};
}

Json block_json(const BlockReport& b, const Plot3dFormat& format) {
    Json bounds = Json::array();
    for (int axis = 0; axis < 3; ++axis) {
        bounds.push_back(coordinate(b.bounds_min[axis], format));
        bounds.push_back(coordinate(b.bounds_max[axis], format));
    }
    Json by_axis = Json::object();
    for (std::size_t a = 0; a < 3; ++a) by_axis[std::string(1, "ijk"[a])] = edges_json(b.edges_by_axis[a]);
    Json fields = Json::object();
    for (const FieldRange& f : b.fields)  // no valid value: null, not a made-up number
        fields[f.name] = f.count == 0 ? Json{{"min", nullptr}, {"max", nullptr}}
                                      : Json{{"min", float32_number(f.min)}, {"max", float32_number(f.max)}};
    Json block{{"dims", {b.dims.nx, b.dims.ny, b.dims.nz}},
               {"bounds", bounds},
               {"edge_length", edges_json(b.edges)},
               {"edge_length_by_axis", by_axis},
               {"cells", cells_json(b.cells)},
               {"blanked_nodes", b.blanked_nodes},
               {"fringe_nodes", b.fringe_nodes},
               {"non_finite_nodes", b.non_finite_nodes},
               {"fields", fields}};
    if (b.conditions)  // the Q header, stored as float32
        block["solution"] = Json{{"mach", float32_number(b.conditions->mach)},
                                 {"alpha", float32_number(b.conditions->alpha)},
                                 {"reynolds", float32_number(b.conditions->reynolds)},
                                 {"time", float32_number(b.conditions->time)}};
    return block;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

std::string format_line(const Plot3dFormat& f) {
    if (f.ascii) return "ASCII, " + std::string(f.iblank ? "iblank" : "no iblank");
    return std::string(f.byte_order == ByteOrder::Big ? "big-endian" : "little-endian") + ", " +
           (f.record_markers ? "Fortran record markers" : "no record markers") + ", " +
           (f.precision == Plot3dPrecision::float64 ? "float64" : "float32") + ", " +
           (f.iblank ? "iblank" : "no iblank") + (f.multi_block ? ", multi-block header" : "");
}

std::string edge_line(const EdgeLengthStats& e) {
    return "min " + number(e.min) + ", smallest non-zero " + number(e.min_nonzero) + ", max " +
           number(e.max) + ", " + std::to_string(e.zero_count) + " of " + std::to_string(e.count) +
           " zero-length";
}

void write_block_table(std::ostringstream& out, const BlockReport& b) {
    const CellClassification& c = b.cells;
    out << "  dims              " << b.dims.nx << " x " << b.dims.ny << " x " << b.dims.nz << "\n"
        << "  bounds            x [" << number(b.bounds_min.x) << ", " << number(b.bounds_max.x) << "]  y ["
        << number(b.bounds_min.y) << ", " << number(b.bounds_max.y) << "]  z [" << number(b.bounds_min.z)
        << ", " << number(b.bounds_max.z) << "]\n"
        << "  edge length       " << edge_line(b.edges) << "\n";
    for (std::size_t a = 0; a < 3; ++a)
        out << "    along "
            << "ijk"[a] << "         " << edge_line(b.edges_by_axis[a]) << "\n";
    out << "  cells             " << c.total << " (" << (c.handedness == Handedness::left ? "left" : "right")
        << "-handed)\n"
        << "    degenerate      " << c.degenerate << "\n"
        << "    inverted        " << c.inverted << "\n"
        << "    non-planar face " << c.nonplanar_faces << "\n"
        << "    non-convex      " << c.nonconvex << "\n"
        << "    touch invalid   " << c.touches_invalid << "\n"
        << "  blanked nodes     " << b.blanked_nodes << " (iblank 0)\n"
        << "  fringe nodes      " << b.fringe_nodes << " (iblank < 0: overset fringe, drawn)\n"
        << "  non-finite nodes  " << b.non_finite_nodes << "\n";
    if (b.conditions)
        out << "  solution          free-stream Mach " << number(b.conditions->mach) << ", alpha "
            << number(b.conditions->alpha) << " deg, Reynolds " << number(b.conditions->reynolds) << ", time "
            << number(b.conditions->time) << "\n";
    for (const FieldRange& f : b.fields)
        out << "  field " << f.name << std::string(f.name.size() < 12 ? 12 - f.name.size() : 1, ' ')
            << (f.count == 0 ? std::string("no valid values")
                             : "min " + number(f.min) + ", max " + number(f.max))
            << "\n";
}

}  // namespace

std::string info_json(const Plot3dFormat& format, std::span<const BlockReport> blocks) {
    Json doc{{"format", format_json(format)}, {"blocks", Json::array()}};
    for (const BlockReport& b : blocks) doc["blocks"].push_back(block_json(b, format));
    return doc.dump() + "\n";
}

std::string info_table(const std::filesystem::path& grid, const Plot3dFormat& format,
                       std::span<const BlockReport> blocks) {
    std::ostringstream out;
    out << grid.string() << ": PLOT3D grid, " << format_line(format) << ", " << blocks.size()
        << (blocks.size() == 1 ? " block\n" : " blocks\n");
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        out << "block " << b << " of " << blocks.size() << "\n";
        write_block_table(out, blocks[b]);
    }
    return out.str();
}

namespace {

Json rectilinear_block_json(const RectilinearReport& r) {
    Json bounds = Json::array();
    for (int axis = 0; axis < 3; ++axis) {
        bounds.push_back(r.bounds_min[axis]);
        bounds.push_back(r.bounds_max[axis]);
    }
    Json by_axis = Json::object();
    for (std::size_t a = 0; a < 3; ++a) by_axis[std::string(1, "ijk"[a])] = edges_json(r.edges_by_axis[a]);
    Json fields = Json::object();
    for (const FieldRange& f : r.fields)
        fields[f.name] = f.count == 0 ? Json{{"min", nullptr}, {"max", nullptr}}
                                      : Json{{"min", float32_number(f.min)}, {"max", float32_number(f.max)}};
    return Json{{"dims", {r.dims.nx, r.dims.ny, r.dims.nz}},
                {"samples", r.samples},
                {"empty_nodes", r.empty_nodes},
                {"bounds", bounds},
                {"edge_length", edges_json(r.edges)},
                {"edge_length_by_axis", by_axis},
                {"fields", fields}};
}

}  // namespace

bool is_rectilinear_volume_file(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    for (const std::string& known : readable_volume_extensions())
        if (ext == known) return true;
    return false;
}

std::string rectilinear_info_json(const std::filesystem::path& file, const RectilinearReport& report) {
    Json doc{{"format", {{"kind", "rectilinear"}, {"extension", lower_extension(file)}, {"blocks", 1}}},
             {"blocks", Json::array({rectilinear_block_json(report)})}};
    return doc.dump() + "\n";
}

std::string rectilinear_info_table(const std::filesystem::path& file, const RectilinearReport& r) {
    std::ostringstream out;
    out << file.string() << ": rectilinear volume (" << lower_extension(file) << "), 1 block\n"
        << "block 0 of 1\n"
        << "  dims              " << r.dims.nx << " x " << r.dims.ny << " x " << r.dims.nz << "\n"
        << "  samples           " << r.samples << " (" << r.empty_nodes << " empty)\n"
        << "  bounds            x [" << number(r.bounds_min.x) << ", " << number(r.bounds_max.x) << "]  y ["
        << number(r.bounds_min.y) << ", " << number(r.bounds_max.y) << "]  z [" << number(r.bounds_min.z)
        << ", " << number(r.bounds_max.z) << "]\n"
        << "  node distance     min " << number(r.edges.min) << ", max " << number(r.edges.max) << "\n";
    for (std::size_t a = 0; a < 3; ++a)
        out << "    along " << "xyz"[a] << "         min " << number(r.edges_by_axis[a].min) << ", max "
            << number(r.edges_by_axis[a].max) << "\n";
    for (const FieldRange& f : r.fields)
        out << "  field " << f.name << std::string(f.name.size() < 12 ? 12 - f.name.size() : 1, ' ')
            << (f.count == 0 ? std::string("no valid values")
                             : "min " + number(f.min) + ", max " + number(f.max))
            << "\n";
    return out.str();
}

namespace {

std::string rectilinear_info_report(const InfoOptions& options) {
    if (options.solution)
        throw InputError(SourceLocation(*options.solution),
                         "a rectilinear volume holds its fields itself and takes no solution file",
                         "hexray info VOLUME [--field NAME]");
    const RectilinearGrid grid = read_volume(options.grid);
    RectilinearReport report;
    try {
        report = make_rectilinear_report(grid, options.fields);
    } catch (const InputError& e) {
        throw InputError(SourceLocation(options.grid), e.what());
    }
    return options.json ? rectilinear_info_json(options.grid, report) : rectilinear_info_table(options.grid, report);
}

// Every cell touching a blanked or non-finite node leaves nothing to report
// on but the nodes themselves: almost surely the wrong file or layout.
void check_some_cell_usable(const std::filesystem::path& grid, std::span<const BlockReport> reports) {
    std::size_t cells = 0, unusable = 0;
    for (const BlockReport& r : reports) {
        cells += r.cells.total;
        unusable += r.cells.touches_invalid;
    }
    if (cells > 0 && unusable == cells)
        throw InputError(SourceLocation(grid),
                         "no usable cell: each of its " + std::to_string(cells) +
                             " cells touches a blanked node or a non-finite coordinate",
                         "at least one cell whose 8 corners are valid");
}

// A VTK structured grid: PLOT3D's block report, every field of the file
// unless --field names some.
std::string structured_grid_info_report(const InfoOptions& options) {
    if (options.solution)
        throw InputError(SourceLocation(*options.solution), "a VTK structured grid holds its fields itself",
                         "no solution file with a .vts or .vtk grid");
    check_memory_budget(estimate_info_memory(options.grid, std::nullopt, std::max<std::size_t>(options.fields.size(), 1)),
                        memory_limit(options.max_memory), options.grid);
    const std::vector<CurvilinearGrid> blocks = read_structured_grid(options.grid);
    std::vector<BlockReport> reports;
    for (const CurvilinearGrid& grid : blocks) {
        std::vector<std::string> fields = options.fields;
        if (fields.empty())
            for (const NamedField& f : grid.fields()) fields.push_back(f.name);
        try {
            reports.push_back(make_block_report(grid, nullptr, fields, options.gas));
        } catch (const InputError& e) {
            throw InputError(SourceLocation(options.grid), e.what());
        }
    }
    const std::string ext = lower_extension(options.grid);
    if (options.json) {
        Plot3dFormat doubles;
        doubles.ascii = true;  // coordinates written as they were read, not as float32
        Json doc{{"format", {{"kind", "structured_grid"}, {"extension", ext}, {"blocks", reports.size()}}},
                 {"blocks", Json::array()}};
        for (const BlockReport& b : reports) doc["blocks"].push_back(block_json(b, doubles));
        return doc.dump() + "\n";
    }
    std::ostringstream out;
    out << options.grid.string() << ": VTK structured grid (" << ext << "), " << reports.size()
        << (reports.size() == 1 ? " block\n" : " blocks\n");
    for (std::size_t b = 0; b < reports.size(); ++b) {
        out << "block " << b << " of " << reports.size() << "\n";
        write_block_table(out, reports[b]);
    }
    return out.str();
}

}  // namespace

std::string info_report(const InfoOptions& options) {
    if (is_structured_grid_file(options.grid)) return structured_grid_info_report(options);
    if (is_rectilinear_volume_file(options.grid)) return rectilinear_info_report(options);
    check_memory_budget(estimate_info_memory(options.grid, options.solution, options.fields.size()),
                        memory_limit(options.max_memory), options.grid);
    const Plot3dOverrides overrides = plot3d_overrides(options);
    const Plot3dGridFile grid = read_plot3d_grid(options.grid, overrides);
    std::optional<Plot3dSolutionFile> solution;
    if (options.solution) {
        std::vector<GridDims> dims;
        for (const CurvilinearGrid& g : grid.blocks) dims.push_back(g.dims());
        solution = read_plot3d_solution(*options.solution, dims, overrides);
        if (solution->blocks.size() != grid.blocks.size())
            throw InputError(SourceLocation(*options.solution),
                             "has " + std::to_string(solution->blocks.size()) + " blocks, the grid " +
                                 std::to_string(grid.blocks.size()));
    }
    std::vector<BlockReport> reports;
    for (std::size_t b = 0; b < grid.blocks.size(); ++b)
        reports.push_back(make_block_report(grid.blocks[b], solution ? &solution->blocks[b] : nullptr,
                                            options.fields, options.gas));
    check_some_cell_usable(options.grid, reports);
    return options.json ? info_json(grid.format, reports) : info_table(options.grid, grid.format, reports);
}

int run_info(const InfoOptions& options) {
    const std::string report = info_report(options);
    std::fwrite(report.data(), 1, report.size(), stdout);
    return 0;
}

}  // namespace hexray

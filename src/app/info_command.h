#pragma once
// `hexray info`: R's Table 1 for a PLOT3D grid (and, given one, its Q
// solution), per block, as a readable table or as JSON whose shape tools
// outside the project rely on; and for a rectilinear volume file (.vti .vtr
// .vtk .nrrd .nhdr .mhd .mha .viper), in the same shapes: R's Interpolate-1
// and -2 columns.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/plot3d_layout_options.h"
#include "grid/derived_fields.h"
#include "grid/grid_report.h"
#include "io/plot3d_file.h"

namespace hexray {

struct InfoOptions : Plot3dLayoutOptions {
    std::filesystem::path grid;
    std::optional<std::filesystem::path> solution;
    std::vector<std::string> fields;
    bool json = false;
    GasConstants gas;
    std::optional<std::string> max_memory;      // --max-memory SIZE; default: the memory available
};

/// The JSON document: {"format": {...}, "blocks": [{...}, ...]}.
std::string info_json(const Plot3dFormat& format, std::span<const BlockReport> blocks);
/// The same, as a table for people.
std::string info_table(const std::filesystem::path& grid, const Plot3dFormat& format,
                       std::span<const BlockReport> blocks);

/// True when `path` names a rectilinear volume file (by its extension).
bool is_rectilinear_volume_file(const std::filesystem::path& path);

/// The rectilinear report as JSON, {"format": {"kind": "rectilinear", ...},
/// "blocks": [{...}]}, one block with the PLOT3D block's keys where they
/// mean the same (dims, bounds, edge_length, edge_length_by_axis, fields)
/// and its own ("samples", "empty_nodes").
std::string rectilinear_info_json(const std::filesystem::path& file, const RectilinearReport& report);
std::string rectilinear_info_table(const std::filesystem::path& file, const RectilinearReport& report);

/// Reads the files and returns what `hexray info` prints. User mistakes throw InputError.
std::string info_report(const InfoOptions& options);
/// Prints info_report(options) on stdout; returns the exit status.
int run_info(const InfoOptions& options);

}  // namespace hexray

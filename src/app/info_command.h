#pragma once
// `hexray info`: R's Table 1 for a PLOT3D grid (and, given one, its Q
// solution), per block, as a readable table or as JSON whose shape tools
// outside the project rely on.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/derived_fields.h"
#include "grid/grid_report.h"
#include "io/plot3d_file.h"

namespace hexray {

struct InfoOptions {
    std::filesystem::path grid;
    std::optional<std::filesystem::path> solution;
    std::vector<std::string> fields;
    bool json = false;
    GasConstants gas;
    // PLOT3D layout overrides as typed on the command line; checked here.
    std::optional<std::string> byte_order;      // little | big
    std::optional<std::string> record_markers;  // yes | no
    std::optional<std::string> precision;       // float32 | float64
    std::optional<std::string> iblank;          // yes | no
    std::optional<std::string> multi_block;     // yes | no
    std::optional<std::string> max_memory;      // --max-memory SIZE; default: the memory available
};

/// The overrides the options name. A value outside its list is an InputError.
Plot3dOverrides plot3d_overrides(const InfoOptions& options);

/// The JSON document: {"format": {...}, "blocks": [{...}, ...]}.
std::string info_json(const Plot3dFormat& format, std::span<const BlockReport> blocks);
/// The same, as a table for people.
std::string info_table(const std::filesystem::path& grid, const Plot3dFormat& format,
                       std::span<const BlockReport> blocks);

/// Reads the files and returns what `hexray info` prints. User mistakes throw InputError.
std::string info_report(const InfoOptions& options);
/// Prints info_report(options) on stdout; returns the exit status.
int run_info(const InfoOptions& options);

}  // namespace hexray

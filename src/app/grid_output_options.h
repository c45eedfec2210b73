#pragma once
// The options every command that writes a rectangular grid from curvilinear
// or scattered data takes (`resample`, `splat`): the output file, worker
// threads, the gas constants for derived fields, --stats and --quiet.

#include <filesystem>
#include <optional>

#include "grid/derived_fields.h"
#include "io/volume_file.h"  // VolumeWriteOptions

namespace CLI {
class App;
}

namespace hexray {

struct GridOutputOptions {
    std::filesystem::path output;
    std::optional<int> threads;
    GasConstants gas;
    bool stats = false;
    bool quiet = false;
};

/// Registers -o/--output (required), --threads, --gamma, --gas-constant,
/// --stats and -q/--quiet on `command`.
void add_grid_output_options(CLI::App& command, GridOutputOptions& options);

/// How a grid output is written: with its `valid` array always (its readers
/// always find it), VTK XML as raw appended data (as VTK's own writers can:
/// no base64 pass over the bytes, a third fewer of them; ParaView reads it
/// alike).
VolumeWriteOptions grid_write_options(const std::filesystem::path& output);

/// .vti and .vtr take the planes as they are made (io/streamed_vtk_xml.h):
/// the output is never in memory whole, and writing it overlaps the work;
/// the other formats want the grid whole.
bool streams_planes(const std::filesystem::path& output);

}  // namespace hexray

#pragma once
// `hexray resample`: a curvilinear grid (PLOT3D, or a VTK structured grid)
// resampled onto a rectilinear one (R §4–5, M §4.3–4.7) and written as
// .vti (the default), .vtr, .vtk, .nrrd/.nhdr or .viper. Parses and
// delegates: the work is in resample/ and io/.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "app/grid_output_options.h"
#include "app/plot3d_layout_options.h"
#include "resample/carving.h"

namespace CLI {
class App;
}

namespace hexray {

struct ResampleOptions : Plot3dLayoutOptions, GridOutputOptions {
    std::filesystem::path grid;
    std::optional<std::filesystem::path> solution;
    std::string field;
    std::string method;
    std::optional<std::string> dims;   // --dims NXxNYxNZ
    std::optional<double> scale;       // --scale S
    std::optional<std::string> box;    // --box x0,x1,y0,y1,z0,z1
    std::optional<std::string> carve;  // --carve i0:i1,j0:j1,k0:k1
    std::optional<std::size_t> block;  // --block N, 0-based
};

void add_resample_command(CLI::App& app, ResampleOptions& options);

/// "80x64x64" (or "80X64X64"): three node counts of at least 1 whose product
/// stays below 2³²; InputError naming --dims otherwise.
GridDims parse_resample_dims(std::string_view text);
/// "x0,x1,y0,y1,z0,z1": six finite numbers, min before max on each axis.
std::array<double, 6> parse_resample_box(std::string_view text);
/// "i0:i1,j0:j1,k0:k1": inclusive node indices (see resample/carving.h); a
/// part left empty or ":" takes the whole axis ("2:30,,").
NodeRanges parse_carve(std::string_view text);

/// The output path: `output` itself, with ".vti" added when it has no
/// extension. InputError for an extension hexray cannot write.
std::filesystem::path resample_output_path(const std::filesystem::path& output);

/// Reads, resamples and writes; prints the --stats line on stdout. User
/// mistakes throw InputError before the output exists; returns the exit status.
int run_resample(const ResampleOptions& options);

}  // namespace hexray

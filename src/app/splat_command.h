#pragma once
// `hexray splat`: M's `map` program (M §4.3–4.7). Points — a structured
// grid's nodes (PLOT3D, VTK structured, any rectilinear volume), or a CSV or
// PLY point cloud — splatted onto a rectangular grid with an A-buffer
// (gaussian, density) or Z-buffer filter, at constant or variable plane
// spacing, and written as .vti (constant spacing; the default), .vtr
// (variable; its default), .vtk, .nrrd/.nhdr or .viper. Parses and
// delegates: the work is in resample/ and io/.

#include <filesystem>
#include <optional>
#include <string>

#include "app/grid_output_options.h"
#include "app/plot3d_layout_options.h"

namespace CLI {
class App;
}

namespace hexray {

struct SplatOptions : Plot3dLayoutOptions, GridOutputOptions {
    std::filesystem::path input;
    std::optional<std::filesystem::path> solution;
    std::string field;
    std::string filter;
    std::optional<std::string> dims;   // --dims NXxNYxNZ
    std::optional<double> scale;       // --scale S
    double radius_multiplier = 1.0;    // M's m
    double sigmas = 2.0;               // M's n
    bool adaptive_radius = false;
    std::string spacing = "constant";  // constant | variable
    bool force_range = false;          // M's -f
    std::optional<std::string> box;    // --box x0,x1,y0,y1,z0,z1
    std::optional<std::string> carve;  // --carve i0:i1,j0:j1,k0:k1
    std::optional<std::size_t> block;  // --block N, 0-based
};

void add_splat_command(CLI::App& app, SplatOptions& options);

/// The output path: `output`, with .vti (constant spacing) or .vtr
/// (variable) added when it has none. InputError for an extension hexray
/// cannot write, or .vti for variable spacing (it holds even spacing only).
std::filesystem::path splat_output_path(const std::filesystem::path& output, bool variable_spacing);

/// Reads, splats and writes; prints the --stats line on stdout. User
/// mistakes throw InputError before the output exists; returns the exit status.
int run_splat(const SplatOptions& options);

}  // namespace hexray

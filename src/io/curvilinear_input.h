#pragma once
// Curvilinear grids as a command reads them: a PLOT3D grid (and Q solution)
// or a VTK structured grid (.vts, .vtk), and the one field the command asks
// for, the grid's own or derived from the solution. `hexray resample` reads
// its input this way; the scene reader's curvilinear_volume does the same
// for scene keys.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/derived_fields.h"
#include "grid/flow_solution.h"
#include "io/plot3d_file.h"

namespace hexray {

struct CurvilinearInput {
    std::vector<CurvilinearGrid> blocks;
    std::vector<FlowSolution> solutions;  // empty, or one per block
};

/// .vts and .vtk are VTK structured grids (which take no solution file);
/// anything else is PLOT3D, laid out as detected or as `overrides` say.
/// Errors are InputErrors naming the file.
CurvilinearInput read_curvilinear_input(const std::filesystem::path& grid,
                                        const std::optional<std::filesystem::path>& solution,
                                        const Plot3dOverrides& overrides);

/// Gives every block the field `name`: its own, or derived from its solution
/// (grid/derived_fields.h). InputError at `grid_file` naming the fields
/// there are, or saying a derived field needs a solution.
void provide_field(CurvilinearInput& input, const std::string& name, const GasConstants& gas,
                   const std::filesystem::path& grid_file);

}  // namespace hexray

#pragma once
// Curvilinear grids stored as VTK structured grids: legacy .vtk files with
// DATASET STRUCTURED_GRID (ASCII or BINARY) and XML StructuredGrid (.vts)
// files. Point-data scalar arrays become fields; a 3-component array (VECTORS,
// or e.g. Momentum) becomes four: NAME_magnitude, NAME_x, NAME_y, NAME_z.

#include <filesystem>
#include <vector>

#include "grid/curvilinear_grid.h"

namespace hexray {

/// The file's blocks (a serial VTK file holds one). Which format it is comes
/// from its first bytes, not its name; errors are InputErrors.
std::vector<CurvilinearGrid> read_structured_grid(const std::filesystem::path& path);

/// True for a .vts file, and for a legacy .vtk file whose header says
/// DATASET STRUCTURED_GRID (a .vtk file may hold a rectilinear volume instead).
bool is_structured_grid_file(const std::filesystem::path& path);

}  // namespace hexray

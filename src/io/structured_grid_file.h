#pragma once
// Curvilinear grids stored as VTK structured grids: legacy .vtk files with
// DATASET STRUCTURED_GRID (ASCII or BINARY) and XML StructuredGrid (.vts)
// files. Point-data scalar arrays become fields; vector arrays are left out.

#include <filesystem>
#include <vector>

#include "grid/curvilinear_grid.h"

namespace hexray {

/// The file's blocks (a serial VTK file holds one). Which format it is comes
/// from its first bytes, not its name; errors are InputErrors.
std::vector<CurvilinearGrid> read_structured_grid(const std::filesystem::path& path);

}  // namespace hexray

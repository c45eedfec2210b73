#pragma once
// VTK legacy files (.vtk): DATASET STRUCTURED_POINTS and RECTILINEAR_GRID,
// ASCII or BINARY (binary data is big-endian, as the format requires), the
// point data as SCALARS and FIELD arrays. Layout per the VTK file-format
// documentation ("Simple Legacy Formats").

#include <filesystem>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"

namespace hexray {

RectilinearGrid read_vtk_legacy(const std::filesystem::path& path);

/// STRUCTURED_POINTS when the grid is evenly spaced, RECTILINEAR_GRID (double
/// coordinates) otherwise. Encoding Default/Binary or Ascii; byte order must
/// be big-endian or unset.
void write_vtk_legacy(const std::filesystem::path& path, const RectilinearGrid& grid,
                      const VolumeWriteOptions& options);

}  // namespace hexray

#pragma once
// VTK legacy files (.vtk): DATASET STRUCTURED_POINTS and RECTILINEAR_GRID
// (and STRUCTURED_GRID, for the curvilinear grid reader),
// ASCII or BINARY (binary data is big-endian, as the format requires), the
// point data as SCALARS and FIELD arrays. Layout per the VTK file-format
// documentation ("Simple Legacy Formats").

#include <filesystem>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"
#include "io/volume/vtk_dataset.h"

namespace hexray {

/// A STRUCTURED_GRID is refused: it is curvilinear (see read_vtk_legacy_dataset).
RectilinearGrid read_vtk_legacy(const std::filesystem::path& path);
/// Any of the three dataset kinds, as read.
VtkDataset read_vtk_legacy_dataset(const std::filesystem::path& path);

/// STRUCTURED_POINTS when the grid is evenly spaced, RECTILINEAR_GRID (double
/// coordinates) otherwise. Encoding Default/Binary or Ascii; byte order must
/// be big-endian or unset.
void write_vtk_legacy(const std::filesystem::path& path, const RectilinearGrid& grid,
                      const VolumeWriteOptions& options);

}  // namespace hexray

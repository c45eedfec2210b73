#pragma once
// One entry point for rectilinear volume files, dispatching on the file
// extension: .vti .vtr (VTK XML), .vtk (VTK legacy), .nrrd .nhdr (NRRD),
// .mhd .mha (MetaImage, read only), .viper (M §4.6–4.7's VIPER text file).

#include <filesystem>
#include <string>
#include <vector>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"

namespace hexray {

/// Every problem with the file (missing, unknown extension, malformed,
/// inconsistent sizes) throws InputError naming the file and the place.
RectilinearGrid read_volume(const std::filesystem::path& path);

/// Writes through a temporary file and a rename: on any error no file is left.
void write_volume(const std::filesystem::path& path, const RectilinearGrid& grid,
                  const VolumeWriteOptions& options = {});

/// Extensions read_volume accepts, lower case with the dot.
std::vector<std::string> readable_volume_extensions();
std::vector<std::string> writable_volume_extensions();

}  // namespace hexray

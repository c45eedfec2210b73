#pragma once
// NRRD volumes: .nrrd (header and data in one file) and .nhdr (header with a
// detached data file), one scalar field, raw, gzip or text encoding. Layout
// per the NRRD file format specification (teem, NRRD0001-NRRD0005 readable,
// NRRD0004 written).

#include <filesystem>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"

namespace hexray {

/// The field is named after the "content" field, or "scalars" without one.
RectilinearGrid read_nrrd(const std::filesystem::path& path);

/// Writes one field (the first, or the single one in options.fields); needs
/// an evenly spaced grid. Empty nodes are NaN, so a grid with empty nodes
/// needs a float type. A ".nhdr" path writes its data beside it as
/// STEM.raw or STEM.raw.gz.
void write_nrrd(const std::filesystem::path& path, const RectilinearGrid& grid,
                const VolumeWriteOptions& options);

}  // namespace hexray

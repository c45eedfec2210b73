#pragma once
// VTK XML serial files: ImageData (.vti) and RectilinearGrid (.vtr) (and
// StructuredGrid (.vts), for the curvilinear grid reader), one
// Piece, point data as DataArrays in ascii, inline base64 ("binary") or raw
// appended form, UInt32 or UInt64 block headers, either byte order, and
// zlib-compressed blocks (vtkZLibDataCompressor). Layout per the VTK
// file-format documentation ("XML File Formats").

#include <filesystem>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"
#include "io/volume/vtk_dataset.h"

namespace hexray {

/// Reads either rectilinear kind; the VTKFile element's type says which. A
/// StructuredGrid is refused: it is curvilinear (see read_vtk_xml_dataset).
RectilinearGrid read_vtk_xml(const std::filesystem::path& path);
/// ImageData, RectilinearGrid or StructuredGrid, as read.
VtkDataset read_vtk_xml_dataset(const std::filesystem::path& path);

enum class VtkXmlKind { ImageData, RectilinearGrid };

/// ImageData needs an evenly spaced grid (InputError otherwise); encoding
/// Default/Binary (inline base64), Appended (raw) or Ascii.
void write_vtk_xml(const std::filesystem::path& path, const RectilinearGrid& grid, VtkXmlKind kind,
                   const VolumeWriteOptions& options);

}  // namespace hexray

#pragma once
// VTK XML serial files: ImageData (.vti) and RectilinearGrid (.vtr) (and
// StructuredGrid (.vts), for the curvilinear grid reader), one
// Piece, point data as DataArrays in ascii, inline base64 ("binary") or raw
// appended form, UInt32 or UInt64 block headers, either byte order, and
// zlib-compressed blocks (vtkZLibDataCompressor). Layout per the VTK
// file-format documentation ("XML File Formats").

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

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

/// A point array whose bytes the caller writes itself (native byte order).
struct VtkXmlArraySpec {
    std::string name;
    ValueType type = ValueType::Float32;
    std::uint64_t bytes = 0;
};

/// A raw-appended VTK XML file laid out around point arrays it does not
/// hold, so that they can be written piece by piece as they are made (a
/// splat streams its planes): every byte but the arrays' own, at its offset,
/// exactly as write_vtk_xml writes a grid of `shape`'s planes with those
/// arrays (first array the Scalars), header_type and byte order from
/// `options`, which must ask for raw appended data in the machine's order.
/// `target` names the file in messages (InputError: ImageData of uneven
/// planes).
struct VtkXmlRawLayout {
    struct Text {
        std::uint64_t offset = 0;
        std::string bytes;
    };
    std::vector<Text> texts;                   // the XML, the arrays' size headers, what follows
    std::vector<std::uint64_t> array_offsets;  // where each array's first byte goes
    std::vector<std::uint64_t> array_sizes;    // and how many bytes it has
    std::uint64_t size = 0;                    // the whole file's
};
VtkXmlRawLayout vtk_xml_raw_layout(const std::filesystem::path& target, const RectilinearGrid& shape, VtkXmlKind kind,
                                   std::span<const VtkXmlArraySpec> arrays, const VolumeWriteOptions& options);

}  // namespace hexray

// Writing VTK XML ImageData and RectilinearGrid files (see vtk_xml.h).

#include <limits>
#include <pugixml.hpp>
#include <sstream>

#include "io/volume/encodings.h"
#include "io/volume/file_output.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"
#include "io/volume/vtk_xml.h"
#include "io/volume/vtk_xml_types.h"

namespace hexray {

namespace {

// The size VTK itself uses for compressed blocks: small enough for random access.
constexpr std::size_t kCompressionBlockSize = 1 << 15;

struct Packed {
    std::vector<std::byte> header;
    std::vector<std::byte> payload;
};

class VtkXmlWriter {
public:
    VtkXmlWriter(const std::filesystem::path& path, const VolumeWriteOptions& options);
    void write(const RectilinearGrid& grid, VtkXmlKind kind);

private:
    void check_options() const;
    pugi::xml_node add_dataset(pugi::xml_node root, const RectilinearGrid& grid, VtkXmlKind kind);
    void add_array(pugi::xml_node parent, const std::string& name, ValueType type,
                   std::span<const std::byte> data, const std::string& ascii);
    Packed pack(std::span<const std::byte> data) const;
    void append_header_value(std::vector<std::byte>& out, std::uint64_t value) const;
    std::string document_text() const;

    std::filesystem::path path_;
    SourceLocation target_;
    VolumeWriteOptions options_;
    ByteOrder order_;
    pugi::xml_document doc_;
    std::vector<std::byte> appended_;
};

VtkXmlWriter::VtkXmlWriter(const std::filesystem::path& path, const VolumeWriteOptions& options)
    : path_(path),
      target_(in_file(path)),
      options_(options),
      order_(options.byte_order.value_or(native_byte_order())) {
    check_options();
}

void VtkXmlWriter::check_options() const {
    if (options_.encoding == VolumeEncoding::Gzip) {
        throw InputError(target_, "VTK XML has no gzip encoding",
                         "encoding binary, appended or ascii (compress for zlib blocks)");
    }
    if (options_.compress && options_.encoding == VolumeEncoding::Ascii) {
        throw InputError(target_, "ascii data cannot be compressed", "compress off for ascii");
    }
}

std::string extent_text(const GridDims& d) {
    return "0 " + std::to_string(d.nx - 1) + " 0 " + std::to_string(d.ny - 1) + " 0 " +
           std::to_string(d.nz - 1);
}

std::string triple_text(glm::dvec3 v) {
    return format_real(v.x) + " " + format_real(v.y) + " " + format_real(v.z);
}

void VtkXmlWriter::write(const RectilinearGrid& grid, VtkXmlKind kind) {
    const auto arrays = arrays_for_writing(grid, options_, true, target_);
    pugi::xml_node root = doc_.append_child("VTKFile");
    root.append_attribute("type") = kind == VtkXmlKind::ImageData ? "ImageData" : "RectilinearGrid";
    root.append_attribute("version") = "1.0";
    root.append_attribute("byte_order") = order_ == ByteOrder::Big ? "BigEndian" : "LittleEndian";
    root.append_attribute("header_type") =
        options_.header_type == VtkHeaderType::UInt64 ? "UInt64" : "UInt32";
    if (options_.compress) root.append_attribute("compressor") = "vtkZLibDataCompressor";
    pugi::xml_node piece = add_dataset(root, grid, kind);
    pugi::xml_node point_data = piece.append_child("PointData");
    point_data.append_attribute("Scalars") = arrays.front().name.c_str();
    const bool ascii = options_.encoding == VolumeEncoding::Ascii;
    if (options_.encoding == VolumeEncoding::Appended && !options_.compress) {
        std::size_t bytes = 0;  // one allocation for the whole appended section
        for (const auto& array : arrays) bytes += 8 + array.values.size() * value_size(array.type);
        appended_.reserve(bytes);
    }
    for (const auto& array : arrays) {
        // Encoded even for ascii: encoding is what checks that the values fit the type.
        add_array(point_data, array.name, array.type,
                  encode_values(array.values, array.type, order_, target_),
                  ascii ? format_values(array.values, is_integer(array.type), 9) : "");
    }
    piece.append_child("CellData");
    if (kind == VtkXmlKind::RectilinearGrid) {
        pugi::xml_node coordinates = piece.append_child("Coordinates");
        static constexpr const char* kNames[] = {"x", "y", "z"};
        for (int axis = 0; axis < 3; ++axis) {
            const auto& planes = grid.planes(axis);
            std::string text;
            for (double p : planes) text += format_real(p) + " ";
            add_array(coordinates, kNames[axis], ValueType::Float64,
                      encode_doubles(planes, ValueType::Float64, order_, target_), text);
        }
    }
    const std::string text = document_text();
    if (options_.encoding != VolumeEncoding::Appended) return save_file(path_, {text});
    // The raw bytes go to the file as they are, never copied into the text.
    const std::size_t end = text.rfind("</VTKFile>");
    const std::string_view xml(text);
    save_file(path_, {xml.substr(0, end), "  <AppendedData encoding=\"raw\">\n   _", as_chars(appended_),
                      "\n  </AppendedData>\n", xml.substr(end)});
}

pugi::xml_node VtkXmlWriter::add_dataset(pugi::xml_node root, const RectilinearGrid& grid, VtkXmlKind kind) {
    const std::string extent = extent_text(grid.dims());
    pugi::xml_node dataset;
    if (kind == VtkXmlKind::ImageData) {
        const glm::dvec3 spacing = require_uniform_spacing(grid, target_, ".vti (ImageData)");
        dataset = root.append_child("ImageData");
        dataset.append_attribute("WholeExtent") = extent.c_str();
        dataset.append_attribute("Origin") = triple_text(grid.bounds_min()).c_str();
        dataset.append_attribute("Spacing") = triple_text(spacing).c_str();
    } else {
        dataset = root.append_child("RectilinearGrid");
        dataset.append_attribute("WholeExtent") = extent.c_str();
    }
    pugi::xml_node piece = dataset.append_child("Piece");
    piece.append_attribute("Extent") = extent.c_str();
    return piece;
}

void VtkXmlWriter::add_array(pugi::xml_node parent, const std::string& name, ValueType type,
                             std::span<const std::byte> data, const std::string& ascii) {
    pugi::xml_node array = parent.append_child("DataArray");
    array.append_attribute("type") = std::string(vtk_xml_type_name(type)).c_str();
    array.append_attribute("Name") = name.c_str();
    array.append_attribute("NumberOfComponents") = "1";
    if (options_.encoding == VolumeEncoding::Ascii) {
        array.append_attribute("format") = "ascii";
        array.text().set(ascii.c_str());
        return;
    }
    if (options_.encoding == VolumeEncoding::Appended) {
        array.append_attribute("format") = "appended";
        array.append_attribute("offset") = std::to_string(appended_.size()).c_str();
        if (!options_.compress) {  // header and bytes straight in, no packed copy between
            append_header_value(appended_, data.size());
            appended_.insert(appended_.end(), data.begin(), data.end());
            return;
        }
        const Packed packed = pack(data);
        appended_.insert(appended_.end(), packed.header.begin(), packed.header.end());
        appended_.insert(appended_.end(), packed.payload.begin(), packed.payload.end());
        return;
    }
    const Packed packed = pack(data);
    // VTK's reader expects the header and the data base64-encoded separately.
    array.append_attribute("format") = "binary";
    array.text().set((base64_encode(packed.header) + base64_encode(packed.payload)).c_str());
}

void VtkXmlWriter::append_header_value(std::vector<std::byte>& out, std::uint64_t value) const {
    const bool wide = options_.header_type == VtkHeaderType::UInt64;
    if (!wide && value > std::numeric_limits<std::uint32_t>::max()) {
        throw InputError(target_,
                         "an array of " + std::to_string(value) + " bytes overflows a UInt32 block header",
                         "header type UInt64");
    }
    append_unsigned(out, value, wide ? 8 : 4, order_);
}

Packed VtkXmlWriter::pack(std::span<const std::byte> data) const {
    Packed packed;
    if (!options_.compress) {
        append_header_value(packed.header, data.size());
        packed.payload.assign(data.begin(), data.end());
        return packed;
    }
    const std::size_t blocks = (data.size() + kCompressionBlockSize - 1) / kCompressionBlockSize;
    append_header_value(packed.header, blocks);
    append_header_value(packed.header, kCompressionBlockSize);
    append_header_value(packed.header, data.size() % kCompressionBlockSize);
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t start = b * kCompressionBlockSize;
        const auto block = compress_bytes(
            data.subspan(start, std::min(kCompressionBlockSize, data.size() - start)), ZlibWrapper::Zlib);
        append_header_value(packed.header, block.size());
        packed.payload.insert(packed.payload.end(), block.begin(), block.end());
    }
    return packed;
}

std::string VtkXmlWriter::document_text() const {
    std::ostringstream out;
    doc_.save(out, "  ");
    return out.str();
}

}  // namespace

void write_vtk_xml(const std::filesystem::path& path, const RectilinearGrid& grid, VtkXmlKind kind,
                   const VolumeWriteOptions& options) {
    VtkXmlWriter(path, options).write(grid, kind);
}

}  // namespace hexray

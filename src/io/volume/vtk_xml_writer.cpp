// Writing VTK XML ImageData and RectilinearGrid files (see vtk_xml.h).

#include <algorithm>
#include <array>
#include <limits>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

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
    VtkXmlRawLayout raw_layout(const RectilinearGrid& shape, VtkXmlKind kind, std::span<const VtkXmlArraySpec> arrays);

private:
    void check_options() const;
    pugi::xml_node begin_document(VtkXmlKind kind);
    pugi::xml_node add_dataset(pugi::xml_node root, const RectilinearGrid& grid, VtkXmlKind kind);
    void add_coordinates(pugi::xml_node piece, const RectilinearGrid& grid, VtkXmlKind kind);
    void add_array(pugi::xml_node parent, const std::string& name, ValueType type,
                   std::span<const std::byte> data, const std::string& ascii);
    void add_raw_array_entry(pugi::xml_node array, std::uint64_t size);
    std::vector<std::string_view> appended_parts(const std::string& text) const;
    Packed pack(std::span<const std::byte> data) const;
    void append_header_value(std::vector<std::byte>& out, std::uint64_t value) const;
    std::string document_text() const;

    std::filesystem::path path_;
    SourceLocation target_;
    VolumeWriteOptions options_;
    ByteOrder order_;
    bool raw_appended() const { return options_.encoding == VolumeEncoding::Appended && !options_.compress; }
    void add_arrays(pugi::xml_node point_data, const RectilinearGrid& grid);
    void save(const std::string& text) const;

    pugi::xml_document doc_;
    std::vector<std::byte> appended_;  // compressed appended data
    // Raw appended data, as parts of the file: each array's header (in
    // raw_headers_) then its bytes, from the grid itself where they are
    // already what is written (array_views_for_writing), else from encoded_.
    std::size_t raw_size_ = 0;
    std::vector<std::array<std::byte, 8>> raw_headers_;
    std::vector<std::vector<std::byte>> encoded_;
    // The appended section's parts in file order; a hole (no bytes, its
    // size) stands for an array the caller writes (raw_layout).
    struct RawPart {
        std::string_view bytes;
        bool is_hole = false;
        std::uint64_t hole = 0;
    };
    std::vector<RawPart> raw_parts_;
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

pugi::xml_node VtkXmlWriter::begin_document(VtkXmlKind kind) {
    pugi::xml_node root = doc_.append_child("VTKFile");
    root.append_attribute("type") = kind == VtkXmlKind::ImageData ? "ImageData" : "RectilinearGrid";
    root.append_attribute("version") = "1.0";
    root.append_attribute("byte_order") = order_ == ByteOrder::Big ? "BigEndian" : "LittleEndian";
    root.append_attribute("header_type") =
        options_.header_type == VtkHeaderType::UInt64 ? "UInt64" : "UInt32";
    if (options_.compress) root.append_attribute("compressor") = "vtkZLibDataCompressor";
    return root;
}

void VtkXmlWriter::add_coordinates(pugi::xml_node piece, const RectilinearGrid& grid, VtkXmlKind kind) {
    if (kind != VtkXmlKind::RectilinearGrid) return;
    pugi::xml_node coordinates = piece.append_child("Coordinates");
    static constexpr const char* kNames[] = {"x", "y", "z"};
    encoded_.reserve(encoded_.size() + 3);  // the views into encoded_ stay put
    for (int axis = 0; axis < 3; ++axis) {
        const auto& planes = grid.planes(axis);
        std::string text;
        for (double p : planes) text += format_real(p) + " ";
        encoded_.push_back(encode_doubles(planes, ValueType::Float64, order_, target_));
        add_array(coordinates, kNames[axis], ValueType::Float64, encoded_.back(), text);
    }
}

void VtkXmlWriter::write(const RectilinearGrid& grid, VtkXmlKind kind) {
    pugi::xml_node piece = add_dataset(begin_document(kind), grid, kind);
    add_arrays(piece.append_child("PointData"), grid);
    piece.append_child("CellData");
    add_coordinates(piece, grid, kind);
    save(document_text());
}

VtkXmlRawLayout VtkXmlWriter::raw_layout(const RectilinearGrid& shape, VtkXmlKind kind,
                                         std::span<const VtkXmlArraySpec> arrays) {
    if (!raw_appended() || order_ != native_byte_order() || arrays.empty())
        throw std::invalid_argument("vtk_xml_raw_layout: needs raw appended data in the machine's byte order, "
                                    "and at least one array");
    raw_headers_.reserve(arrays.size() + 3);  // the views into raw_headers_ stay put
    pugi::xml_node piece = add_dataset(begin_document(kind), shape, kind);
    pugi::xml_node point_data = piece.append_child("PointData");
    point_data.append_attribute("Scalars") = arrays.front().name.c_str();
    for (const VtkXmlArraySpec& spec : arrays) {
        pugi::xml_node array = point_data.append_child("DataArray");
        array.append_attribute("type") = std::string(vtk_xml_type_name(spec.type)).c_str();
        array.append_attribute("Name") = spec.name.c_str();
        array.append_attribute("NumberOfComponents") = "1";
        add_raw_array_entry(array, spec.bytes);
        raw_parts_.back() = RawPart{{}, true, spec.bytes};  // the caller's bytes go here
    }
    piece.append_child("CellData");
    add_coordinates(piece, shape, kind);
    VtkXmlRawLayout layout;
    const auto add_text = [&layout](std::string_view bytes) {
        if (layout.texts.empty() || layout.texts.back().offset + layout.texts.back().bytes.size() != layout.size)
            layout.texts.push_back({layout.size, {}});
        layout.texts.back().bytes += bytes;
        layout.size += bytes.size();
    };
    const std::string text = document_text();
    const std::vector<std::string_view> parts = appended_parts(text);
    add_text(parts[0]);
    add_text(parts[1]);
    for (const RawPart& part : raw_parts_) {
        if (!part.is_hole) {
            add_text(part.bytes);
            continue;
        }
        layout.array_offsets.push_back(layout.size);
        layout.array_sizes.push_back(part.hole);
        layout.size += part.hole;
    }
    for (std::size_t p = 2 + raw_parts_.size(); p < parts.size(); ++p) add_text(parts[p]);
    return layout;
}

void VtkXmlWriter::add_arrays(pugi::xml_node point_data, const RectilinearGrid& grid) {
    // Reserved so the views into raw_headers_ and encoded_ stay put.
    raw_headers_.reserve(grid.fields().size() + 4);
    encoded_.reserve(grid.fields().size() + 4);
    const bool native = order_ == native_byte_order();
    if (raw_appended() && native)
        if (const auto views = array_views_for_writing(grid, options_, true, target_)) {
            point_data.append_attribute("Scalars") = views->front().name.c_str();
            for (const auto& view : *views) add_array(point_data, view.name, view.type, view.bytes, "");
            return;
        }
    const auto arrays = arrays_for_writing(grid, options_, true, target_);
    point_data.append_attribute("Scalars") = arrays.front().name.c_str();
    const bool ascii = options_.encoding == VolumeEncoding::Ascii;
    if (options_.encoding == VolumeEncoding::Appended && options_.compress) {
        std::size_t bytes = 0;  // one allocation for the whole appended section
        for (const auto& array : arrays) bytes += 8 + array.values.size() * value_size(array.type);
        appended_.reserve(bytes);
    }
    for (const auto& array : arrays) {
        // Encoded even for ascii: encoding is what checks that the values fit the type.
        encoded_.push_back(encode_values(array.values, array.type, order_, target_));
        add_array(point_data, array.name, array.type, encoded_.back(),
                  ascii ? format_values(array.values, is_integer(array.type), 9) : "");
    }
}

// The file as parts: the XML `text` around the appended section (in
// raw_layout, the arrays the caller writes are empty parts here).
std::vector<std::string_view> VtkXmlWriter::appended_parts(const std::string& text) const {
    const std::size_t end = text.rfind("</VTKFile>");
    const std::string_view xml(text);
    std::vector<std::string_view> parts{xml.substr(0, end), "  <AppendedData encoding=\"raw\">\n   _"};
    if (raw_appended())
        for (const RawPart& part : raw_parts_) parts.push_back(part.bytes);
    else
        parts.push_back(as_chars(appended_));
    parts.insert(parts.end(), {"\n  </AppendedData>\n", xml.substr(end)});
    return parts;
}

// The raw bytes go to the file as they are, never copied into the text.
void VtkXmlWriter::save(const std::string& text) const {
    if (options_.encoding != VolumeEncoding::Appended) return save_file(path_, {text});
    save_file(path_, appended_parts(text));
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
        if (raw_appended()) {  // the header, then the bytes where they lie: no copy
            add_raw_array_entry(array, data.size());
            raw_parts_.back().bytes = {reinterpret_cast<const char*>(data.data()), data.size()};
            return;
        }
        array.append_attribute("format") = "appended";
        array.append_attribute("offset") = std::to_string(appended_.size()).c_str();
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

// A raw appended array's attributes and its size header; its bytes are
// the part after the header (left empty here).
void VtkXmlWriter::add_raw_array_entry(pugi::xml_node array, std::uint64_t size) {
    array.append_attribute("format") = "appended";
    array.append_attribute("offset") = std::to_string(raw_size_).c_str();
    std::vector<std::byte> header;
    append_header_value(header, size);
    std::array<std::byte, 8>& kept = raw_headers_.emplace_back();
    std::copy(header.begin(), header.end(), kept.begin());
    raw_parts_.push_back({{reinterpret_cast<const char*>(kept.data()), header.size()}});
    raw_parts_.push_back({});
    raw_size_ += header.size() + size;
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

VtkXmlRawLayout vtk_xml_raw_layout(const std::filesystem::path& target, const RectilinearGrid& shape, VtkXmlKind kind,
                                   std::span<const VtkXmlArraySpec> arrays, const VolumeWriteOptions& options) {
    return VtkXmlWriter(target, options).raw_layout(shape, kind, arrays);
}

}  // namespace hexray

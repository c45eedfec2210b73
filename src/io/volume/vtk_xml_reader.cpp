// Reading VTK XML ImageData and RectilinearGrid files (see vtk_xml.h).

#include <algorithm>
#include <array>
#include <pugixml.hpp>
#include <span>

#include "io/volume/encodings.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"
#include "io/volume/vtk_xml.h"
#include "io/volume/vtk_xml_types.h"

namespace hexray {

namespace {

struct Extent {
    std::int64_t low[3];
    NodeCounts counts;
};

class VtkXmlReader {
public:
    explicit VtkXmlReader(const std::filesystem::path& path) : file_(path), bytes_(read_file_bytes(path)) {}
    VtkDataset read();

private:
    void split_appended_section();
    void parse_xml();
    void read_file_attributes(const pugi::xml_node& root);
    Extent read_extent(const pugi::xml_node& node, const char* attribute) const;
    std::array<std::vector<double>, 3> image_planes(const pugi::xml_node& image, const Extent& extent) const;
    std::array<std::vector<double>, 3> coordinate_planes(const pugi::xml_node& piece,
                                                         const Extent& extent) const;
    std::vector<glm::dvec3> structured_points(const pugi::xml_node& piece, const Extent& extent) const;
    std::vector<VolumeArray> point_arrays(const pugi::xml_node& piece, std::uint64_t count) const;
    std::vector<std::byte> array_bytes(const pugi::xml_node& array, std::uint64_t count,
                                       ValueType type) const;
    std::vector<std::byte> appended_bytes(const pugi::xml_node& array, std::uint64_t expected) const;
    std::vector<std::byte> unpack(std::span<const std::byte> stored, std::uint64_t expected,
                                  const SourceLocation& where) const;
    std::vector<std::byte> inflate_blocks(std::span<const std::byte> stored, std::uint64_t expected,
                                          const SourceLocation& where) const;
    template <typename Out>
    std::vector<Out> read_array(const pugi::xml_node& array, std::uint64_t count) const;
    ValueType array_type(const pugi::xml_node& array) const;
    SourceLocation where(const pugi::xml_node& node) const;
    SourceLocation where_offset(std::ptrdiff_t offset) const;

    std::filesystem::path file_;
    std::string bytes_;
    std::string xml_;
    std::size_t appended_start_ = 0;  // file offset just past the '_' marker
    bool has_appended_ = false;
    pugi::xml_document doc_;
    ByteOrder order_ = ByteOrder::Little;
    std::size_t header_size_ = 4;
    bool compressed_ = false;
};

VtkDataset VtkXmlReader::read() {
    split_appended_section();
    parse_xml();
    const pugi::xml_node root = doc_.child("VTKFile");
    read_file_attributes(root);
    const std::string type = root.attribute("type").as_string();
    const pugi::xml_node dataset = root.child(type.c_str());
    const Extent whole = read_extent(dataset, "WholeExtent");
    const auto pieces = std::distance(dataset.children("Piece").begin(), dataset.children("Piece").end());
    if (pieces != 1) {
        throw InputError(where(dataset), "the " + type + " has " + std::to_string(pieces) + " pieces",
                         "exactly one Piece");
    }
    const pugi::xml_node piece = dataset.child("Piece");
    const Extent extent = read_extent(piece, "Extent");
    if (!std::equal(extent.low, extent.low + 3, whole.low) ||
        extent.counts.node_count != whole.counts.node_count) {
        throw InputError(where(piece), "the Piece Extent differs from the WholeExtent",
                         "one Piece covering the whole extent");
    }
    VtkDataset result;
    result.structured_grid = type == "StructuredGrid";
    result.dims = {extent.counts.n[0], extent.counts.n[1], extent.counts.n[2]};
    if (result.structured_grid) {
        result.points = structured_points(piece, extent);
    } else {
        result.planes =
            type == "ImageData" ? image_planes(dataset, extent) : coordinate_planes(piece, extent);
    }
    result.arrays = point_arrays(piece, extent.counts.node_count);
    result.where = where(piece);
    return result;
}

// Raw appended data is not XML; hand pugixml only the text before it, with the
// open elements closed, and keep the bytes after the '_' marker for later.
void VtkXmlReader::split_appended_section() {
    const std::size_t tag = bytes_.find("<AppendedData");
    if (tag == std::string::npos) {
        xml_ = bytes_;
        return;
    }
    const std::size_t tag_end = bytes_.find('>', tag);
    const std::size_t marker = bytes_.find_first_not_of(" \t\r\n", tag_end + 1);
    if (tag_end == std::string::npos || marker == std::string::npos || bytes_[marker] != '_') {
        throw InputError(at_byte(file_, tag), "AppendedData without its '_' marker",
                         "'_' right before the appended bytes");
    }
    has_appended_ = true;
    appended_start_ = marker + 1;
    xml_ = bytes_.substr(0, marker) + "</AppendedData></VTKFile>";
}

void VtkXmlReader::parse_xml() {
    const pugi::xml_parse_result result = doc_.load_buffer(xml_.data(), xml_.size());
    if (!result) {
        throw InputError(where_offset(result.offset),
                         std::string("not well-formed XML: ") + result.description(), "a VTK XML file");
    }
    const pugi::xml_node root = doc_.child("VTKFile");
    if (!root) throw InputError(in_file(file_), "no VTKFile element", "a VTK XML file");
    const std::string type = root.attribute("type").as_string();
    if (type != "ImageData" && type != "RectilinearGrid" && type != "StructuredGrid") {
        throw InputError(where(root), "VTKFile type '" + type + "' is not supported",
                         "ImageData or RectilinearGrid, or StructuredGrid for a curvilinear grid");
    }
    if (!root.child(type.c_str())) {
        throw InputError(where(root), "no " + type + " element", "<" + type + "> in VTKFile");
    }
}

void VtkXmlReader::read_file_attributes(const pugi::xml_node& root) {
    const std::string order = root.attribute("byte_order").as_string("LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian") {
        throw InputError(where(root), "byte_order '" + order + "'", "LittleEndian or BigEndian");
    }
    order_ = order == "BigEndian" ? ByteOrder::Big : ByteOrder::Little;
    const std::string header = root.attribute("header_type").as_string("UInt32");
    if (header != "UInt32" && header != "UInt64") {
        throw InputError(where(root), "header_type '" + header + "'", "UInt32 or UInt64");
    }
    header_size_ = header == "UInt64" ? 8 : 4;
    const std::string compressor = root.attribute("compressor").as_string();
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor") {
        throw InputError(where(root), "compressor '" + compressor + "' is not supported",
                         "no compressor or vtkZLibDataCompressor");
    }
    compressed_ = !compressor.empty();
}

Extent VtkXmlReader::read_extent(const pugi::xml_node& node, const char* attribute) const {
    const auto words = split_words(node.attribute(attribute).as_string());
    if (words.size() != 6) {
        throw InputError(where(node),
                         std::string(attribute) + " has " + std::to_string(words.size()) + " numbers",
                         "6 integers: x0 x1 y0 y1 z0 z1");
    }
    Extent extent{};
    std::int64_t counts[3];
    for (int axis = 0; axis < 3; ++axis) {
        extent.low[axis] = parse_integer(words[2 * axis], where(node), attribute);
        const std::int64_t high = parse_integer(words[2 * axis + 1], where(node), attribute);
        counts[axis] = high - extent.low[axis] + 1;
    }
    extent.counts = check_node_counts(counts, where(node), std::string(attribute) + " node counts");
    return extent;
}

std::array<std::vector<double>, 3> VtkXmlReader::image_planes(const pugi::xml_node& image,
                                                              const Extent& extent) const {
    auto triple = [&](const char* name, double fallback) {
        const auto words = split_words(image.attribute(name).as_string());
        if (words.empty()) return std::vector<double>(3, fallback);
        if (words.size() != 3) throw InputError(where(image), std::string(name), "3 numbers");
        return parse_reals(words, where(image), name);
    };
    const auto origin = triple("Origin", 0.0);
    const auto spacing = triple("Spacing", 1.0);
    const auto direction = split_words(image.attribute("Direction").as_string());
    if (!direction.empty() &&
        parse_reals(direction, where(image), "Direction") != std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}) {
        throw InputError(where(image), "the image is rotated (Direction is not the identity)",
                         "Direction=\"1 0 0 0 1 0 0 0 1\"");
    }
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) {
        if (!(spacing[axis] > 0.0)) {
            throw InputError(where(image), "Spacing must be positive", "three numbers > 0");
        }
        const double first = origin[axis] + spacing[axis] * double(extent.low[axis]);
        planes[axis] = uniform_planes(extent.counts.n[axis], first, spacing[axis]);
    }
    return planes;
}

std::array<std::vector<double>, 3> VtkXmlReader::coordinate_planes(const pugi::xml_node& piece,
                                                                   const Extent& extent) const {
    const pugi::xml_node coordinates = piece.child("Coordinates");
    std::vector<pugi::xml_node> arrays(coordinates.children("DataArray").begin(),
                                       coordinates.children("DataArray").end());
    if (arrays.size() != 3) {
        throw InputError(where(coordinates ? coordinates : piece),
                         "Coordinates holds " + std::to_string(arrays.size()) + " arrays",
                         "3 DataArrays: x, y and z plane positions");
    }
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) {
        planes[axis] = read_array<double>(arrays[axis], extent.counts.n[axis]);
    }
    return planes;
}

std::vector<glm::dvec3> VtkXmlReader::structured_points(const pugi::xml_node& piece,
                                                        const Extent& extent) const {
    const pugi::xml_node array = piece.child("Points").child("DataArray");
    if (!array || array.attribute("NumberOfComponents").as_int(1) != 3) {
        throw InputError(where(array ? array : piece), "the StructuredGrid has no 3-component Points array",
                         "<Points><DataArray NumberOfComponents=\"3\" ...>");
    }
    // Bounded by what the file could inflate to, so that the byte count below cannot overflow.
    const std::uint64_t values = 3 * extent.counts.node_count;
    if (values > largest_inflated_size(bytes_.size())) {
        throw InputError(where(array), "the extent needs " + std::to_string(values) + " point coordinates",
                         "an extent the file can hold");
    }
    const std::vector<double> xyz = read_array<double>(array, values);
    std::vector<glm::dvec3> points(xyz.size() / 3);
    for (std::size_t n = 0; n < points.size(); ++n) points[n] = {xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]};
    return points;
}

std::vector<VolumeArray> VtkXmlReader::point_arrays(const pugi::xml_node& piece, std::uint64_t count) const {
    std::vector<VolumeArray> arrays;
    for (const pugi::xml_node& array : piece.child("PointData").children("DataArray")) {
        // A vector becomes its magnitude and components; a tensor has no place in a scalar grid.
        const int components = array.attribute("NumberOfComponents").as_int(1);
        if (components != 1 && components != 3) continue;
        const std::string name = array.attribute("Name").as_string();
        if (name.empty()) throw InputError(where(array), "a DataArray has no Name", "Name=\"...\"");
        if (components == 3) add_vector_arrays(arrays, name, read_array<float>(array, 3 * count));
        else arrays.push_back({name, read_array<float>(array, count)});
    }
    return arrays;
}

ValueType VtkXmlReader::array_type(const pugi::xml_node& array) const {
    const std::string name = array.attribute("type").as_string();
    if (auto type = vtk_xml_value_type(name)) return *type;
    throw InputError(where(array), "DataArray type '" + name + "' is not supported",
                     "UInt8, Int8, UInt16, Int16, Int32, UInt32, Float32 or Float64");
}

template <typename Out>
std::vector<Out> VtkXmlReader::read_array(const pugi::xml_node& array, std::uint64_t count) const {
    const ValueType type = array_type(array);
    if (std::string(array.attribute("format").as_string()) == "ascii") {
        const auto words = split_words(array.child_value());
        if (words.size() != count) {
            throw InputError(where(array), "ascii DataArray has " + std::to_string(words.size()) + " values",
                             std::to_string(count));
        }
        std::vector<Out> values(count);
        for (std::size_t i = 0; i < count; ++i) {
            values[i] = static_cast<Out>(parse_real(words[i], where(array), "DataArray value"));
        }
        return values;
    }
    const auto bytes = array_bytes(array, count, type);
    if constexpr (std::is_same_v<Out, double>) {
        return decode_as_double(bytes, type, order_);
    } else {
        return decode_as_float(bytes, type, order_);
    }
}

std::vector<std::byte> VtkXmlReader::array_bytes(const pugi::xml_node& array, std::uint64_t count,
                                                 ValueType type) const {
    const std::uint64_t expected = count * value_size(type);
    const std::string format = array.attribute("format").as_string();
    if (format == "appended") return appended_bytes(array, expected);
    if (format != "binary") {
        throw InputError(where(array), "DataArray format '" + format + "'", "ascii, binary or appended");
    }
    const auto decoded = base64_decode(array.child_value());
    if (!decoded) {
        throw InputError(where(array), "the binary DataArray is not valid base64", "base64 text");
    }
    return unpack(*decoded, expected, where(array));
}

std::vector<std::byte> VtkXmlReader::appended_bytes(const pugi::xml_node& array,
                                                    std::uint64_t expected) const {
    const pugi::xml_node appended = doc_.child("VTKFile").child("AppendedData");
    if (!has_appended_ || !appended) {
        throw InputError(where(array), "format=\"appended\" but the file has no AppendedData",
                         "an AppendedData section");
    }
    const std::string encoding = appended.attribute("encoding").as_string();
    if (encoding != "raw" && encoding != "base64") {
        throw InputError(where(appended), "AppendedData encoding '" + encoding + "' is not supported",
                         "encoding=\"raw\" or \"base64\"");
    }
    const std::int64_t offset =
        parse_integer(array.attribute("offset").as_string(), where(array), "DataArray offset");
    const std::size_t available = bytes_.size() - appended_start_;
    if (offset < 0 || std::uint64_t(offset) >= available) {
        throw InputError(where(array),
                         "DataArray offset " + std::to_string(offset) + " lies outside the appended data",
                         "an offset below " + std::to_string(available));
    }
    const std::size_t begin = appended_start_ + std::size_t(offset);
    if (encoding == "base64") {
        // Offsets count base64 characters; the array's streams (block header,
        // then data) run on towards the closing tag, and unpack takes what it needs.
        const std::size_t end = std::min(bytes_.find('<', begin), bytes_.size());
        const auto decoded = base64_decode(std::string_view(bytes_).substr(begin, end - begin));
        if (!decoded) {
            throw InputError(at_byte(file_, begin), "the appended DataArray is not valid base64",
                             "base64 text");
        }
        return unpack(*decoded, expected, at_byte(file_, begin));
    }
    const auto* start = reinterpret_cast<const std::byte*>(bytes_.data() + begin);
    return unpack({start, available - std::size_t(offset)}, expected, at_byte(file_, begin));
}

std::vector<std::byte> VtkXmlReader::unpack(std::span<const std::byte> stored, std::uint64_t expected,
                                            const SourceLocation& where) const {
    if (compressed_) return inflate_blocks(stored, expected, where);
    require_bytes(header_size_, stored.size(), where, "the block header");
    const std::uint64_t size = decode_unsigned(stored.first(header_size_), order_);
    if (size != expected) {
        throw InputError(where, "the block header says " + std::to_string(size) + " bytes",
                         std::to_string(expected) + " bytes, one value per node");
    }
    require_bytes(size, stored.size() - header_size_, where, "the DataArray");
    const auto data = stored.subspan(header_size_, std::size_t(size));
    return {data.begin(), data.end()};
}

// vtkZLibDataCompressor: [#blocks][block size][last block size or 0][compressed
// size of each block], then the zlib streams one after another.
std::vector<std::byte> VtkXmlReader::inflate_blocks(std::span<const std::byte> stored, std::uint64_t expected,
                                                    const SourceLocation& where) const {
    const std::size_t h = header_size_;
    require_bytes(3 * h, stored.size(), where, "the compression header");
    auto header_value = [&](std::size_t i) { return decode_unsigned(stored.subspan(i * h, h), order_); };
    const std::uint64_t blocks = header_value(0), block_size = header_value(1);
    const std::uint64_t last_size = header_value(2) != 0 ? header_value(2) : block_size;
    const bool consistent = blocks > 0 && block_size > 0 && last_size <= block_size &&
                            blocks - 1 <= expected / block_size &&
                            (blocks - 1) * block_size + last_size == expected;
    if (!consistent) {
        throw InputError(where,
                         "the compression header does not describe " + std::to_string(expected) + " bytes",
                         "blocks that add up to one value per node");
    }
    require_bytes(blocks * h, stored.size() - 3 * h, where, "the compressed block sizes");
    std::vector<std::byte> out;
    out.reserve(std::size_t(expected));
    std::size_t at = (3 + std::size_t(blocks)) * h;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t packed = header_value(3 + std::size_t(b));
        const std::uint64_t size = b + 1 == blocks ? last_size : block_size;
        require_bytes(packed, stored.size() - at, where, "compressed block " + std::to_string(b));
        const auto block = size <= largest_inflated_size(std::size_t(packed))
                               ? inflate_bytes(stored.subspan(at, std::size_t(packed)), size)
                               : std::nullopt;
        if (!block) {
            throw InputError(where, "compressed block " + std::to_string(b) + " is corrupt",
                             "a zlib stream of " + std::to_string(size) + " bytes");
        }
        out.insert(out.end(), block->begin(), block->end());
        at += std::size_t(packed);
    }
    return out;
}

SourceLocation VtkXmlReader::where_offset(std::ptrdiff_t offset) const {
    if (offset < 0) return in_file(file_);
    const auto end = xml_.begin() + std::min<std::ptrdiff_t>(offset, std::ptrdiff_t(xml_.size()));
    return at_line(file_, std::size_t(std::count(xml_.begin(), end, '\n')) + 1);
}

SourceLocation VtkXmlReader::where(const pugi::xml_node& node) const {
    return where_offset(node ? node.offset_debug() : -1);
}

}  // namespace

VtkDataset read_vtk_xml_dataset(const std::filesystem::path& path) { return VtkXmlReader(path).read(); }

RectilinearGrid read_vtk_xml(const std::filesystem::path& path) {
    VtkDataset dataset = read_vtk_xml_dataset(path);
    if (dataset.structured_grid) {
        throw InputError(dataset.where, "a StructuredGrid is a curvilinear grid, not a rectilinear volume",
                         "VTKFile type ImageData or RectilinearGrid");
    }
    return assemble_grid(std::move(dataset.planes), std::move(dataset.arrays), dataset.where);
}

}  // namespace hexray

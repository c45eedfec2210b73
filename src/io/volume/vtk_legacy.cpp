#include "io/volume/vtk_legacy.h"

#include <array>
#include <cctype>
#include <optional>
#include <string>

#include "io/volume/file_output.h"
#include "io/volume/text_header.h"
#include "io/volume/value_codec.h"
#include "io/volume/volume_arrays.h"

namespace hexray {

namespace {

constexpr std::string_view kSupportedTypes =
    "unsigned_char, char, signed_char, unsigned_short, short, unsigned_int, int, float or double";

struct LegacyTypeName {
    std::string_view name;
    ValueType type;
};
// The first name of a type is the one we write.
constexpr LegacyTypeName kLegacyTypeNames[] = {
    {"unsigned_char", ValueType::UInt8}, {"char", ValueType::Int8},
    {"signed_char", ValueType::Int8},    {"unsigned_short", ValueType::UInt16},
    {"short", ValueType::Int16},         {"unsigned_int", ValueType::UInt32},
    {"int", ValueType::Int32},           {"float", ValueType::Float32},
    {"double", ValueType::Float64},
};

ValueType legacy_type(std::string_view token, const SourceLocation& where) {
    const std::string lower = to_lower(token);
    for (const auto& entry : kLegacyTypeNames) {
        if (entry.name == lower) return entry.type;
    }
    throw InputError(where, "unsupported data type '" + std::string(token) + "'",
                     std::string(kSupportedTypes));
}

std::string_view legacy_type_name(ValueType type) {
    for (const auto& entry : kLegacyTypeNames) {
        if (entry.type == type) return entry.name;
    }
    return "float";
}

// VTK writes names with spaces and other awkward bytes as %XX (vtkDataWriter).
std::string encode_name(std::string_view name) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : name) {
        if (c <= ' ' || c >= 0x7f || c == '%') {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        } else {
            out += char(c);
        }
    }
    return out;
}

std::string decode_name(std::string_view name) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
        if (name[i] == '%' && i + 2 < name.size() && std::isxdigit((unsigned char)name[i + 1]) &&
            std::isxdigit((unsigned char)name[i + 2])) {
            out += char(std::stoi(std::string(name.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += name[i];
        }
    }
    return out;
}

enum class Section { Geometry, PointData, CellData };

class LegacyVtkReader {
public:
    LegacyVtkReader(std::string_view text, const std::filesystem::path& file) : cursor_(text, file) {}
    VtkDataset read();

private:
    void read_preamble();
    std::string read_geometry();
    void read_geometry_keyword(const std::string& keyword);
    void read_coordinates(int axis);
    void read_points();
    void read_scalars();
    void read_field();
    void skip_tuples(std::uint64_t components_per_tuple);
    void read_vectors();
    void skip_metadata();
    std::uint64_t read_section_count(std::string_view keyword);
    std::vector<std::string_view> keyword_arguments(std::size_t at_least, std::string_view usage);
    template <typename Out>
    std::vector<Out> read_values(std::uint64_t count, ValueType type, std::string_view what);
    template <typename Out>
    std::vector<Out> read_ascii_values(std::uint64_t count, std::string_view what);
    std::array<std::vector<double>, 3> planes() const;

    TextCursor cursor_;
    bool binary_ = false;
    bool rectilinear_ = false;
    bool structured_grid_ = false;
    Section section_ = Section::Geometry;
    std::uint64_t section_count_ = 0;
    std::optional<NodeCounts> dims_;
    glm::dvec3 origin_{0.0};
    glm::dvec3 spacing_{1.0};
    std::array<std::vector<double>, 3> coordinates_;
    std::vector<double> points_;  // x y z per node
    std::vector<VolumeArray> arrays_;
};

VtkDataset LegacyVtkReader::read() {
    read_preamble();
    std::string keyword = read_geometry();
    while (!keyword.empty()) {
        if (keyword == "point_data" || keyword == "cell_data") {
            section_ = keyword == "point_data" ? Section::PointData : Section::CellData;
            section_count_ = read_section_count(keyword);
        } else if (section_ == Section::Geometry) {
            throw InputError(cursor_.here(), "'" + keyword + "' before POINT_DATA",
                             "POINT_DATA n before the point arrays");
        } else if (keyword == "scalars") {
            read_scalars();
        } else if (keyword == "field") {
            read_field();
        } else if (keyword == "vectors") {
            read_vectors();
        } else if (keyword == "normals") {
            skip_tuples(3);
        } else if (keyword == "tensors") {
            skip_tuples(9);
        } else if (keyword == "metadata") {
            skip_metadata();
        } else {
            throw InputError(cursor_.here(), "unsupported keyword '" + keyword + "'",
                             "SCALARS, FIELD, VECTORS, NORMALS, TENSORS or METADATA");
        }
        keyword = to_lower(cursor_.next_token());
    }
    if (section_ == Section::Geometry) {
        throw InputError(cursor_.here(), "the file has no POINT_DATA", "POINT_DATA with SCALARS");
    }
    VtkDataset dataset;
    dataset.structured_grid = structured_grid_;
    dataset.dims = {dims_->n[0], dims_->n[1], dims_->n[2]};
    if (structured_grid_) {
        if (points_.empty()) throw InputError(in_file(cursor_.file()), "POINTS missing", "POINTS n dataType");
        dataset.points.resize(points_.size() / 3);
        for (std::size_t n = 0; n < dataset.points.size(); ++n)
            dataset.points[n] = {points_[3 * n], points_[3 * n + 1], points_[3 * n + 2]};
    } else {
        dataset.planes = planes();
    }
    dataset.arrays = std::move(arrays_);
    dataset.where = in_file(cursor_.file());
    return dataset;
}

void LegacyVtkReader::read_preamble() {
    const auto version = cursor_.next_line();
    if (!version || version->rfind("# vtk DataFile Version", 0) != 0) {
        throw InputError(cursor_.here(), "not a VTK legacy file",
                         "'# vtk DataFile Version x.x' on the first line");
    }
    if (!cursor_.next_line()) {
        throw InputError(cursor_.here(), "the file ends after its first line", "a title line");
    }
    // VTK's reader takes the next word, so blank lines after the title are
    // fine (ironProt.vtk has one).
    const std::string_view format = cursor_.next_token();
    const std::string mode = to_lower(format);
    if (mode != "ascii" && mode != "binary") {
        throw InputError(cursor_.here(), "unknown file format '" + std::string(format) + "'",
                         "ASCII or BINARY after the title line");
    }
    cursor_.rest_of_line();
    binary_ = mode == "binary";
}

std::string LegacyVtkReader::read_geometry() {
    if (to_lower(cursor_.next_token()) != "dataset") {
        throw InputError(cursor_.here(), "no DATASET keyword",
                         "DATASET STRUCTURED_POINTS or "
                         "DATASET RECTILINEAR_GRID");
    }
    const std::string kind = to_lower(trim(cursor_.rest_of_line()));
    if (kind != "structured_points" && kind != "rectilinear_grid" && kind != "structured_grid") {
        throw InputError(cursor_.here(), "unsupported dataset '" + kind + "'",
                         "STRUCTURED_POINTS, RECTILINEAR_GRID or STRUCTURED_GRID");
    }
    rectilinear_ = kind == "rectilinear_grid";
    structured_grid_ = kind == "structured_grid";
    for (;;) {
        std::string keyword = to_lower(cursor_.next_token());
        if (keyword.empty() || keyword == "point_data" || keyword == "cell_data") {
            if (!dims_) throw InputError(cursor_.here(), "no DIMENSIONS", "DIMENSIONS nx ny nz");
            return keyword;
        }
        read_geometry_keyword(keyword);
    }
}

void LegacyVtkReader::read_geometry_keyword(const std::string& keyword) {
    if (keyword == "dimensions") {
        dims_ = parse_node_counts(keyword_arguments(3, "DIMENSIONS nx ny nz"), cursor_.here(), "DIMENSIONS");
    } else if (structured_grid_ && keyword == "points") {
        read_points();
    } else if (!rectilinear_ && !structured_grid_ &&
               (keyword == "origin" || keyword == "spacing" || keyword == "aspect_ratio")) {
        const auto v = parse_reals(keyword_arguments(3, "three numbers"), cursor_.here(), keyword);
        if (keyword != "origin" && !(v[0] > 0.0 && v[1] > 0.0 && v[2] > 0.0)) {
            throw InputError(cursor_.here(), "SPACING must be positive", "three numbers > 0");
        }
        (keyword == "origin" ? origin_ : spacing_) = glm::dvec3(v[0], v[1], v[2]);
    } else if (rectilinear_ && keyword.size() == 13 && keyword.substr(1) == "_coordinates" &&
               keyword[0] >= 'x' && keyword[0] <= 'z') {
        read_coordinates(keyword[0] - 'x');
    } else if (keyword == "field") {
        const auto saved = section_;
        section_ = Section::CellData;  // dataset field data: read past, keep nothing
        read_field();
        section_ = saved;
    } else if (keyword == "metadata") {
        skip_metadata();
    } else {
        throw InputError(cursor_.here(),
                         "unexpected keyword '" + keyword + "' in the " +
                             (rectilinear_       ? "RECTILINEAR_GRID"
                              : structured_grid_ ? "STRUCTURED_GRID"
                                                 : "STRUCTURED_POINTS") +
                             " geometry",
                         rectilinear_       ? "DIMENSIONS, X_COORDINATES, Y_COORDINATES, Z_COORDINATES"
                         : structured_grid_ ? "DIMENSIONS, POINTS"
                                            : "DIMENSIONS, ORIGIN, SPACING");
    }
}

void LegacyVtkReader::read_coordinates(int axis) {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "X_COORDINATES n dataType");
    if (!dims_) throw InputError(where, "coordinates before DIMENSIONS", "DIMENSIONS first");
    const std::int64_t n = parse_integer(args[0], where, "coordinate count");
    if (n < 0 || std::uint64_t(n) != dims_->n[axis]) {
        throw InputError(where, "coordinate count " + std::to_string(n) + " does not match DIMENSIONS",
                         std::to_string(dims_->n[axis]));
    }
    coordinates_[axis] = read_values<double>(std::uint64_t(n), legacy_type(args[1], where), "coordinates");
}

void LegacyVtkReader::read_points() {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "POINTS n dataType");
    if (!dims_) throw InputError(where, "POINTS before DIMENSIONS", "DIMENSIONS first");
    const std::int64_t n = parse_integer(args[0], where, "point count");
    if (n < 0 || std::uint64_t(n) != dims_->node_count) {
        throw InputError(where, "POINTS " + std::to_string(n) + " does not match DIMENSIONS",
                         std::to_string(dims_->node_count) + " points");
    }
    // Three doubles a point must not overflow the byte count read_values checks.
    if (std::uint64_t(n) > (std::uint64_t(1) << 56)) {
        throw InputError(where, "POINTS " + std::to_string(n) + " is absurdly many",
                         "a point count below 2^56");
    }
    points_ = read_values<double>(3 * std::uint64_t(n), legacy_type(args[1], where), "POINTS");
}

std::uint64_t LegacyVtkReader::read_section_count(std::string_view keyword) {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(1, "POINT_DATA n");
    const std::int64_t n = parse_integer(args[0], where, keyword);
    if (keyword == "point_data" && (n < 0 || std::uint64_t(n) != dims_->node_count)) {
        throw InputError(where, "POINT_DATA " + std::to_string(n) + " does not match DIMENSIONS",
                         std::to_string(dims_->node_count) + " points");
    }
    if (n < 0) throw InputError(where, "negative CELL_DATA count", "a count >= 0");
    return std::uint64_t(n);
}

std::vector<std::string_view> LegacyVtkReader::keyword_arguments(std::size_t at_least,
                                                                 std::string_view usage) {
    auto words = split_words(cursor_.rest_of_line());
    if (words.size() < at_least) {
        throw InputError(cursor_.here(), "too few values on the line", std::string(usage));
    }
    return words;
}

void LegacyVtkReader::read_scalars() {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "SCALARS name dataType [numComp]");
    const ValueType type = legacy_type(args[1], where);
    const std::int64_t components = args.size() > 2 ? parse_integer(args[2], where, "numComp") : 1;
    if (components < 1 || components > 4) {
        throw InputError(where, "SCALARS numComp " + std::to_string(components), "1 to 4");
    }
    // LOOKUP_TABLE is optional in VTK's own reader; look ahead without consuming data.
    TextCursor ahead = cursor_;
    if (to_lower(ahead.next_token()) == "lookup_table") {
        ahead.rest_of_line();
        cursor_ = ahead;
    }
    auto values = read_values<float>(section_count_ * std::uint64_t(components), type, "SCALARS");
    if (section_ == Section::PointData && components == 1) {
        arrays_.push_back({decode_name(args[0]), std::move(values)});
    }
}

void LegacyVtkReader::read_field() {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "FIELD name numArrays");
    const std::int64_t count = parse_integer(args[1], where, "numArrays");
    if (count < 0) throw InputError(where, "negative numArrays", "a count >= 0");
    for (std::int64_t a = 0; a < count; ++a) {
        const std::string name = decode_name(cursor_.next_token());
        const auto array_where = cursor_.here();
        const auto spec = keyword_arguments(3, "arrayName numComponents numTuples dataType");
        const std::int64_t components = parse_integer(spec[0], array_where, "numComponents");
        const std::int64_t tuples = parse_integer(spec[1], array_where, "numTuples");
        if (components < 1 || tuples < 0 || std::uint64_t(tuples) > (std::uint64_t(1) << 50) ||
            components > 1024) {
            throw InputError(array_where, "absurd FIELD array size", "numComponents >= 1 and numTuples >= 0");
        }
        auto values = read_values<float>(std::uint64_t(components * tuples),
                                         legacy_type(spec[2], array_where), "FIELD array");
        if (section_ == Section::PointData && std::uint64_t(tuples) == section_count_) {
            if (components == 1) arrays_.push_back({name, std::move(values)});
            if (components == 3) add_vector_arrays(arrays_, name, values);
        }
        TextCursor ahead = cursor_;
        if (to_lower(ahead.next_token()) == "metadata") {
            cursor_ = ahead;
            skip_metadata();
        }
    }
}

void LegacyVtkReader::read_vectors() {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "VECTORS name dataType");
    const auto values = read_values<float>(section_count_ * 3, legacy_type(args[1], where), "VECTORS");
    if (section_ == Section::PointData) add_vector_arrays(arrays_, decode_name(args[0]), values);
}

void LegacyVtkReader::skip_tuples(std::uint64_t components_per_tuple) {
    const auto where = cursor_.here();
    const auto args = keyword_arguments(2, "name dataType");
    read_values<float>(section_count_ * components_per_tuple, legacy_type(args[1], where), "attribute");
}

// VTK 5.1 files carry METADATA blocks (INFORMATION, COMPONENT_NAMES) ending at a blank line.
void LegacyVtkReader::skip_metadata() {
    cursor_.rest_of_line();
    while (auto line = cursor_.next_line()) {
        if (trim(*line).empty()) return;
    }
}

template <typename Out>
std::vector<Out> LegacyVtkReader::read_values(std::uint64_t count, ValueType type, std::string_view what) {
    if (!binary_) return read_ascii_values<Out>(count, what);
    const std::uint64_t needed = count * value_size(type);
    require_bytes(
        needed, cursor_.rest().size(), cursor_.here_byte(),
        std::string(what) + " (" + std::to_string(count) + " " + value_type_name(type) + " values)");
    const auto* start = reinterpret_cast<const std::byte*>(cursor_.rest().data());
    std::vector<Out> values;
    if constexpr (std::is_same_v<Out, double>) {
        values = decode_as_double({start, std::size_t(needed)}, type, ByteOrder::Big);
    } else {
        values = decode_as_float({start, std::size_t(needed)}, type, ByteOrder::Big);
    }
    cursor_.advance(std::size_t(needed));
    return values;
}

template <typename Out>
std::vector<Out> LegacyVtkReader::read_ascii_values(std::uint64_t count, std::string_view what) {
    // Every number takes at least one character and a separator: a count the
    // rest of the file cannot hold is refused before anything is allocated.
    require_bytes(count, cursor_.rest().size() / 2 + 1, cursor_.here(),
                  std::string(what) + " (" + std::to_string(count) + " ASCII values)");
    std::vector<Out> values(count);
    for (std::uint64_t i = 0; i < count; ++i) {
        const std::string_view token = cursor_.next_token();
        if (token.empty()) {
            throw InputError(cursor_.here(),
                             "the file ends after " + std::to_string(i) + " of " + std::to_string(count) +
                                 " " + std::string(what) + " values",
                             "more numbers");
        }
        values[i] = static_cast<Out>(parse_real(token, cursor_.here(), what));
    }
    return values;
}

std::array<std::vector<double>, 3> LegacyVtkReader::planes() const {
    if (rectilinear_) {
        for (int axis = 0; axis < 3; ++axis) {
            if (coordinates_[axis].empty()) {
                throw InputError(in_file(cursor_.file()),
                                 std::string(1, char('X' + axis)) + "_COORDINATES missing",
                                 "X_COORDINATES, Y_COORDINATES and Z_COORDINATES");
            }
        }
        return coordinates_;
    }
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) {
        planes[axis] = uniform_planes(dims_->n[axis], origin_[axis], spacing_[axis]);
    }
    return planes;
}

std::string encode_block(const std::vector<float>& values, ValueType type, bool binary,
                         const SourceLocation& target) {
    if (!binary) return format_values(values, is_integer(type), 9);
    std::string block(as_chars(encode_values(values, type, ByteOrder::Big, target)));
    return block + "\n";
}

std::string coordinates_block(const RectilinearGrid& grid, bool binary, const SourceLocation& target) {
    std::string out;
    for (int axis = 0; axis < 3; ++axis) {
        const auto& planes = grid.planes(axis);
        out +=
            std::string(1, char('X' + axis)) + "_COORDINATES " + std::to_string(planes.size()) + " double\n";
        if (binary) {
            out += as_chars(encode_doubles(planes, ValueType::Float64, ByteOrder::Big, target));
            out += "\n";
        } else {
            for (std::size_t i = 0; i < planes.size(); ++i) {
                out += format_real(planes[i]) + (i + 1 == planes.size() ? "\n" : " ");
            }
        }
    }
    return out;
}

std::string geometry_block(const RectilinearGrid& grid, bool binary, const SourceLocation& target) {
    const GridDims d = grid.dims();
    const std::string dimensions =
        "DIMENSIONS " + std::to_string(d.nx) + " " + std::to_string(d.ny) + " " + std::to_string(d.nz) + "\n";
    if (!grid.is_uniform()) {
        return "DATASET RECTILINEAR_GRID\n" + dimensions + coordinates_block(grid, binary, target);
    }
    const glm::dvec3 origin = grid.bounds_min();
    const glm::dvec3 spacing = grid.uniform_spacing();
    auto triple = [](glm::dvec3 v) {
        return format_real(v.x) + " " + format_real(v.y) + " " + format_real(v.z) + "\n";
    };
    return "DATASET STRUCTURED_POINTS\n" + dimensions + "ORIGIN " + triple(origin) + "SPACING " +
           triple(spacing);
}

void check_legacy_options(const VolumeWriteOptions& options, const SourceLocation& target) {
    if (options.byte_order && *options.byte_order != ByteOrder::Big) {
        throw InputError(target, "legacy VTK binary data is always big-endian", "byte order big or unset");
    }
    if (options.encoding == VolumeEncoding::Appended || options.encoding == VolumeEncoding::Gzip) {
        throw InputError(target, "legacy VTK has no appended or gzip encoding", "encoding ascii or binary");
    }
    if (options.compress) {
        throw InputError(target, "legacy VTK cannot be compressed", "compress off, or .vti/.vtr");
    }
}

}  // namespace

VtkDataset read_vtk_legacy_dataset(const std::filesystem::path& path) {
    const std::string bytes = read_file_bytes(path);
    return LegacyVtkReader(bytes, path).read();
}

RectilinearGrid read_vtk_legacy(const std::filesystem::path& path) {
    VtkDataset dataset = read_vtk_legacy_dataset(path);
    if (dataset.structured_grid) {
        throw InputError(dataset.where, "a STRUCTURED_GRID is a curvilinear grid, not a rectilinear volume",
                         "DATASET STRUCTURED_POINTS or RECTILINEAR_GRID");
    }
    return assemble_grid(std::move(dataset.planes), std::move(dataset.arrays), dataset.where);
}

void write_vtk_legacy(const std::filesystem::path& path, const RectilinearGrid& grid,
                      const VolumeWriteOptions& options) {
    const SourceLocation target = in_file(path);
    check_legacy_options(options, target);
    const bool binary = options.encoding != VolumeEncoding::Ascii;
    std::string text = "# vtk DataFile Version 3.0\nhexray rectilinear volume\n";
    text += binary ? "BINARY\n" : "ASCII\n";
    text += geometry_block(grid, binary, target);
    text += "POINT_DATA " + std::to_string(grid.node_count()) + "\n";
    for (const auto& array : arrays_for_writing(grid, options, true, target)) {
        text += "SCALARS " + encode_name(array.name) + " " + std::string(legacy_type_name(array.type)) +
                " 1\nLOOKUP_TABLE default\n";
        text += encode_block(array.values, array.type, binary, target);
    }
    save_file(path, {text});
}

}  // namespace hexray

#include "io/volume/nrrd.h"

#include <map>

#include "io/atomic_file.h"
#include "io/volume/data_block.h"
#include "io/volume/encodings.h"
#include "io/volume/file_output.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"

namespace hexray {

namespace {

struct NrrdTypeName {
    std::string_view name;
    ValueType type;
};
// The first name of each type is the one we write.
constexpr NrrdTypeName kNrrdTypeNames[] = {
    {"uint8", ValueType::UInt8},
    {"uchar", ValueType::UInt8},
    {"unsigned char", ValueType::UInt8},
    {"uint8_t", ValueType::UInt8},
    {"int8", ValueType::Int8},
    {"signed char", ValueType::Int8},
    {"int8_t", ValueType::Int8},
    {"uint16", ValueType::UInt16},
    {"ushort", ValueType::UInt16},
    {"unsigned short", ValueType::UInt16},
    {"unsigned short int", ValueType::UInt16},
    {"uint16_t", ValueType::UInt16},
    {"int16", ValueType::Int16},
    {"short", ValueType::Int16},
    {"short int", ValueType::Int16},
    {"signed short", ValueType::Int16},
    {"signed short int", ValueType::Int16},
    {"int16_t", ValueType::Int16},
    {"int32", ValueType::Int32},
    {"int", ValueType::Int32},
    {"signed int", ValueType::Int32},
    {"int32_t", ValueType::Int32},
    {"uint32", ValueType::UInt32},
    {"uint", ValueType::UInt32},
    {"unsigned int", ValueType::UInt32},
    {"uint32_t", ValueType::UInt32},
    {"float", ValueType::Float32},
    {"double", ValueType::Float64},
};

// A header field's value and the line it was on.
struct HeaderField {
    std::string value;
    std::size_t line;
};

struct NrrdHeader {
    std::filesystem::path file;
    std::map<std::string, HeaderField> fields;
    std::size_t data_offset = 0;  // attached data starts here
    std::size_t end_line = 1;

    const HeaderField* find(const std::string& key) const {
        auto it = fields.find(key);
        return it == fields.end() ? nullptr : &it->second;
    }
    const HeaderField& require(const std::string& key, std::string_view expected) const {
        if (const auto* f = find(key)) return *f;
        throw InputError(at_line(file, end_line), "the header has no '" + key + "' field",
                         std::string(expected));
    }
    SourceLocation at(const HeaderField& f) const { return at_line(file, f.line); }
};

NrrdHeader read_header(std::string_view text, const std::filesystem::path& file) {
    TextCursor cursor(text, file);
    const auto magic = cursor.next_line();
    if (!magic || magic->size() != 8 || magic->substr(0, 7) != "NRRD000" || (*magic)[7] < '1' ||
        (*magic)[7] > '5') {
        throw InputError(at_line(file, 1), "not a NRRD file", "'NRRD0001' to 'NRRD0005' first");
    }
    NrrdHeader header{file, {}, 0, 1};
    while (auto line = cursor.next_line()) {
        if (trim(*line).empty()) break;  // the blank line before attached data
        if (line->front() == '#') continue;
        if (line->find(":=") != std::string_view::npos) continue;  // key/value pairs: not ours
        const std::size_t colon = line->find(": ");
        if (colon == std::string_view::npos) {
            throw InputError(cursor.here(), "'" + std::string(*line) + "' is not a header field",
                             "'field: value'");
        }
        header.fields[to_lower(line->substr(0, colon))] = {std::string(trim(line->substr(colon + 2))),
                                                           cursor.line()};
    }
    header.data_offset = cursor.offset();
    header.end_line = cursor.line();
    return header;
}

ValueType nrrd_type(const NrrdHeader& header) {
    const auto& f = header.require("type", "type: uint8, int16, float, ...");
    const std::string lower = to_lower(f.value);
    for (const auto& entry : kNrrdTypeNames) {
        if (entry.name == lower) return entry.type;
    }
    throw InputError(header.at(f), "unsupported type '" + f.value + "'",
                     "int8, uint8, int16, uint16, int32, uint32, float or double");
}

NodeCounts nrrd_sizes(const NrrdHeader& header, int& dims) {
    const auto& dimension = header.require("dimension", "dimension: 3");
    const std::int64_t d = parse_integer(dimension.value, header.at(dimension), "dimension");
    if (d < 1 || d > 3) {
        throw InputError(header.at(dimension), "dimension " + std::to_string(d),
                         "1, 2 or 3 (a scalar volume)");
    }
    const auto& sizes = header.require("sizes", "sizes: nx ny nz");
    auto words = split_words(sizes.value);
    if (words.size() != std::size_t(d)) {
        throw InputError(header.at(sizes), "sizes has " + std::to_string(words.size()) + " numbers",
                         std::to_string(d) + ", one per axis");
    }
    while (words.size() < 3) words.push_back("1");
    dims = int(d);
    return parse_node_counts(words, header.at(sizes), "sizes");
}

// "(1.5,0,0)" -> {1.5, 0, 0}
std::vector<double> parse_vector(std::string_view text, const SourceLocation& where) {
    text = trim(text);
    if (text.size() < 2 || text.front() != '(' || text.back() != ')') {
        throw InputError(where, "'" + std::string(text) + "' is not a vector", "(x,y,z)");
    }
    std::string inner(text.substr(1, text.size() - 2));
    for (char& c : inner)
        if (c == ',') c = ' ';
    return parse_reals(split_words(inner), where, "vector component");
}

std::vector<std::string_view> split_vectors(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t at = 0;
    while ((at = text.find_first_not_of(" \t", at)) != std::string_view::npos) {
        const std::size_t end = text[at] == '(' ? text.find(')', at) : text.find(' ', at);
        const std::size_t stop = end == std::string_view::npos ? text.size() : end + (text[at] == '(');
        out.push_back(text.substr(at, stop - at));
        at = stop;
    }
    return out;
}

struct NrrdGeometry {
    glm::dvec3 origin{0.0};
    glm::dvec3 spacing{1.0};
};

NrrdGeometry space_geometry(const NrrdHeader& header, const HeaderField& directions, int dims) {
    NrrdGeometry geometry;
    const auto vectors = split_vectors(directions.value);
    if (vectors.size() != std::size_t(dims)) {
        throw InputError(header.at(directions),
                         "space directions has " + std::to_string(vectors.size()) + " entries",
                         "one (x,y,z) vector per axis");
    }
    for (int axis = 0; axis < dims; ++axis) {
        const auto v = parse_vector(vectors[axis], header.at(directions));
        // Checked first: "()" or "(1)" would leave v[axis] past the end.
        if (v.size() != 3) {
            throw InputError(header.at(directions),
                             "space direction " + std::to_string(axis + 1) + " has " + std::to_string(v.size()) +
                                 " components",
                             "(x,y,z) vectors");
        }
        for (int c = 0; c < 3; ++c) {
            if ((c == axis) != (v[c] != 0.0) || (c == axis && v[c] < 0.0)) {
                throw InputError(header.at(directions), "the axes are rotated, flipped or skewed",
                                 "diagonal space directions with positive steps");
            }
        }
        geometry.spacing[axis] = v[axis];
    }
    if (const auto* origin = header.find("space origin")) {
        const auto o = parse_vector(origin->value, header.at(*origin));
        if (o.size() != 3) throw InputError(header.at(*origin), "space origin", "(x,y,z)");
        geometry.origin = glm::dvec3(o[0], o[1], o[2]);
    }
    return geometry;
}

NrrdGeometry per_axis_geometry(const NrrdHeader& header, int dims) {
    NrrdGeometry geometry;
    auto read_list = [&](const char* key, glm::dvec3& into) {
        const auto* f = header.find(key);
        if (!f) return;
        const auto words = split_words(f->value);
        if (words.size() != std::size_t(dims)) {
            throw InputError(header.at(*f), std::string(key), "one number per axis");
        }
        for (int axis = 0; axis < dims; ++axis) {
            const double v = parse_real(words[axis], header.at(*f), key);
            if (!std::isnan(v)) into[axis] = v;  // "nan" means unknown: keep the default
        }
    };
    read_list("spacings", geometry.spacing);
    read_list("axis mins", geometry.origin);
    const auto* centers = header.find("centers") ? header.find("centers") : header.find("centerings");
    const auto center_words = centers ? split_words(centers->value) : std::vector<std::string_view>{};
    for (int axis = 0; axis < dims && axis < int(center_words.size()); ++axis) {
        // Axis mins mark the edge of a cell-centred axis; its first sample lies half a step in.
        if (center_words[axis] == "cell") geometry.origin[axis] += 0.5 * geometry.spacing[axis];
    }
    return geometry;
}

NrrdGeometry nrrd_geometry(const NrrdHeader& header, int dims) {
    const auto* directions = header.find("space directions");
    const NrrdGeometry g =
        directions ? space_geometry(header, *directions, dims) : per_axis_geometry(header, dims);
    for (int axis = 0; axis < 3; ++axis) {
        if (!(g.spacing[axis] > 0.0)) {
            throw InputError(at_line(header.file, header.end_line), "a spacing is not positive",
                             "steps > 0 along every axis");
        }
    }
    return g;
}

// Allocated only once the data has shown that the sizes fit the file.
std::array<std::vector<double>, 3> nrrd_planes(const NrrdGeometry& g, const NodeCounts& n) {
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) planes[axis] = uniform_planes(n.n[axis], g.origin[axis], g.spacing[axis]);
    return planes;
}

BlockEncoding nrrd_encoding(const NrrdHeader& header) {
    const auto& f = header.require("encoding", "encoding: raw, gzip or text");
    const std::string e = to_lower(f.value);
    if (e == "raw") return BlockEncoding::Raw;
    if (e == "gzip" || e == "gz") return BlockEncoding::Compressed;
    if (e == "text" || e == "txt" || e == "ascii") return BlockEncoding::Text;
    throw InputError(header.at(f), "unsupported encoding '" + f.value + "'", "raw, gzip or text");
}

ByteOrder nrrd_byte_order(const NrrdHeader& header, ValueType type, BlockEncoding encoding) {
    const auto* f = header.find("endian");
    if (!f) {
        if (value_size(type) > 1 && encoding != BlockEncoding::Text) {
            throw InputError(at_line(header.file, header.end_line), "the header has no 'endian'",
                             "endian: little or big, for multi-byte types");
        }
        return native_byte_order();
    }
    const std::string e = to_lower(f->value);
    if (e != "little" && e != "big")
        throw InputError(header.at(*f), "endian '" + f->value + "'", "little or big");
    return e == "big" ? ByteOrder::Big : ByteOrder::Little;
}

std::int64_t skip_field(const NrrdHeader& header, const char* key, std::int64_t lowest) {
    const auto* f = header.find(key);
    if (!f) return 0;
    const std::int64_t value = parse_integer(f->value, header.at(*f), key);
    if (value < lowest) {
        throw InputError(header.at(*f), std::string(key) + " " + f->value,
                         "a count >= " + std::to_string(lowest));
    }
    return value;
}

// The stored data, after the header or in the detached file, less the lines
// and bytes the header says to skip ("byte skip: -1": the data ends the file).
std::string nrrd_stored_data(const NrrdHeader& header, std::string_view text, std::uint64_t raw_size,
                             BlockEncoding encoding) {
    const std::int64_t line_skip = skip_field(header, "line skip", 0);
    const std::int64_t byte_skip = skip_field(header, "byte skip", encoding == BlockEncoding::Raw ? -1 : 0);
    if (byte_skip != 0 && encoding == BlockEncoding::Compressed) {
        throw InputError(header.at(*header.find("byte skip")), "byte skip with gzip data is not supported",
                         "byte skip: 0");
    }
    const auto* data_file = header.find("data file") ? header.find("data file") : header.find("datafile");
    std::string stored;
    SourceLocation where = at_byte(header.file, header.data_offset);
    if (data_file) {
        if (data_file->value.find(' ') != std::string::npos || data_file->value.rfind("LIST", 0) == 0) {
            throw InputError(header.at(*data_file), "multi-file data is not supported", "one data file name");
        }
        where = header.at(*data_file);
        stored = read_data_file(header.file.parent_path() / data_file->value, 0, 0, where);
    } else {
        stored = std::string(text.substr(header.data_offset));
    }
    TextCursor lines(stored, header.file);
    for (std::int64_t i = 0; i < line_skip; ++i) lines.skip_rest_of_line();
    const std::string_view rest = lines.rest();
    if (byte_skip < 0) {
        require_bytes(raw_size, rest.size(), where, "the data");
        return std::string(rest.substr(rest.size() - raw_size));
    }
    require_bytes(std::uint64_t(byte_skip), rest.size(), where, "the byte skip");
    return std::string(rest.substr(std::size_t(byte_skip)));
}

}  // namespace

RectilinearGrid read_nrrd(const std::filesystem::path& path) {
    const std::string text = read_file_bytes(path);
    const NrrdHeader header = read_header(text, path);
    const ValueType type = nrrd_type(header);
    int dims = 3;
    const NodeCounts counts = nrrd_sizes(header, dims);
    const BlockEncoding encoding = nrrd_encoding(header);
    const ByteOrder order = nrrd_byte_order(header, type, encoding);
    const NrrdGeometry geometry = nrrd_geometry(header, dims);
    const std::uint64_t raw_size = counts.node_count * value_size(type);
    const std::string stored = nrrd_stored_data(header, text, raw_size, encoding);
    const auto* content = header.find("content");
    const bool detached = header.find("data file") || header.find("datafile");
    const SourceLocation data_where = detached ? in_file(path) : at_byte(path, header.data_offset);
    std::vector<VolumeArray> arrays;
    arrays.push_back({content && !content->value.empty() ? content->value : std::string(kDefaultFieldName),
                      decode_block(stored, counts.node_count, type, order, encoding, data_where)});
    return assemble_grid(nrrd_planes(geometry, counts), std::move(arrays), in_file(path));
}

}  // namespace hexray

namespace hexray {

namespace {

std::string_view nrrd_type_name(ValueType type) {
    for (const auto& entry : kNrrdTypeNames) {
        if (entry.type == type) return entry.name;
    }
    return "float";
}

VolumeWriteOptions single_field_options(const RectilinearGrid& grid, const VolumeWriteOptions& options,
                                        const SourceLocation& target) {
    if (options.encoding == VolumeEncoding::Appended || options.compress) {
        throw InputError(target, "NRRD has no appended data or zlib blocks", "encoding raw, gzip or ascii");
    }
    if (options.fields.size() > 1) {
        throw InputError(target,
                         "NRRD holds one field, " + std::to_string(options.fields.size()) + " were asked for",
                         "a single field");
    }
    VolumeWriteOptions single = options;
    if (single.fields.empty() && !grid.fields().empty()) single.fields = {grid.fields()[0].name};
    return single;
}

std::string nrrd_header_text(const RectilinearGrid& grid, const OutputArray& array,
                             const VolumeWriteOptions& options, const SourceLocation& target) {
    const glm::dvec3 spacing = require_uniform_spacing(grid, target, "NRRD");
    const glm::dvec3 origin = grid.bounds_min();
    const GridDims d = grid.dims();
    if (array.name.find_first_of("\r\n") != std::string::npos) {
        throw InputError(target, "the field name holds a line break", "a one-line name");
    }
    const auto r = [](double v) { return format_real(v); };
    std::string h = "NRRD0004\n# written by hexray\n";
    h += "type: " + std::string(nrrd_type_name(array.type)) + "\ndimension: 3\n";
    h += "space dimension: 3\n";
    h += "sizes: " + std::to_string(d.nx) + " " + std::to_string(d.ny) + " " + std::to_string(d.nz) + "\n";
    h += "space directions: (" + r(spacing.x) + ",0,0) (0," + r(spacing.y) + ",0) (0,0," + r(spacing.z) +
         ")\n";
    h += "kinds: domain domain domain\n";
    if (value_size(array.type) > 1) {
        const ByteOrder order = options.byte_order.value_or(native_byte_order());
        h += std::string("endian: ") + (order == ByteOrder::Big ? "big" : "little") + "\n";
    }
    h += "encoding: ";
    h += options.encoding == VolumeEncoding::Gzip    ? "gzip\n"
         : options.encoding == VolumeEncoding::Ascii ? "text\n"
                                                     : "raw\n";
    h += "space origin: (" + r(origin.x) + "," + r(origin.y) + "," + r(origin.z) + ")\n";
    h += "content: " + array.name + "\n";
    return h;
}

std::string nrrd_data(const OutputArray& array, const VolumeWriteOptions& options,
                      const SourceLocation& target) {
    const ByteOrder order = options.byte_order.value_or(native_byte_order());
    const auto bytes = encode_values(array.values, array.type, order, target);
    if (options.encoding == VolumeEncoding::Ascii) {
        return format_values(array.values, is_integer(array.type), 9);
    }
    if (options.encoding == VolumeEncoding::Gzip) {
        return std::string(as_chars(compress_bytes(bytes, ZlibWrapper::Gzip)));
    }
    return std::string(as_chars(bytes));
}

}  // namespace

void write_nrrd(const std::filesystem::path& path, const RectilinearGrid& grid,
                const VolumeWriteOptions& options) {
    const SourceLocation target = in_file(path);
    const VolumeWriteOptions single = single_field_options(grid, options, target);
    const auto arrays = arrays_for_writing(grid, single, false, target);
    std::string header = nrrd_header_text(grid, arrays.front(), single, target);
    const std::string data = nrrd_data(arrays.front(), single, target);
    if (to_lower(path.extension().string()) != ".nhdr") {
        save_file(path, {header, "\n", data});
        return;
    }
    const std::string suffix = single.encoding == VolumeEncoding::Gzip    ? ".raw.gz"
                               : single.encoding == VolumeEncoding::Ascii ? ".txt"
                                                                          : ".raw";
    const std::filesystem::path data_path = path.parent_path() / (path.stem().string() + suffix);
    header += "data file: " + data_path.filename().string() + "\n";
    save_file(data_path, {data});
    save_file(path, {header});
}

}  // namespace hexray

#include "io/volume/metaimage.h"

#include <map>

#include "io/volume/data_block.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"

namespace hexray {

namespace {

struct MetaTypeName {
    std::string_view name;
    ValueType type;
};
constexpr MetaTypeName kMetaTypeNames[] = {
    {"MET_UCHAR", ValueType::UInt8},   {"MET_CHAR", ValueType::Int8},      {"MET_USHORT", ValueType::UInt16},
    {"MET_SHORT", ValueType::Int16},   {"MET_INT", ValueType::Int32},      {"MET_UINT", ValueType::UInt32},
    {"MET_FLOAT", ValueType::Float32}, {"MET_DOUBLE", ValueType::Float64},
};

struct MetaValue {
    std::string value;
    std::size_t line;
};

struct MetaHeader {
    std::filesystem::path file;
    std::map<std::string, MetaValue> keys;  // lower-cased keys
    std::size_t data_offset = 0;            // LOCAL data starts here
    std::size_t end_line = 1;

    const MetaValue* find(const std::string& key) const {
        auto it = keys.find(key);
        return it == keys.end() ? nullptr : &it->second;
    }
    const MetaValue& require(const std::string& key, std::string_view expected) const {
        if (const auto* v = find(key)) return *v;
        throw InputError(at_line(file, end_line), "the header has no " + key + " key", std::string(expected));
    }
    SourceLocation at(const MetaValue& v) const { return at_line(file, v.line); }
    bool flag(const std::string& key) const {
        const auto* v = find(key);
        if (!v) return false;
        const std::string lower = to_lower(v->value);
        if (lower == "true" || lower == "1") return true;
        if (lower == "false" || lower == "0") return false;
        throw InputError(at(*v), key + " = " + v->value, "True or False");
    }
};

// ElementDataFile is always the last key: whatever follows it is data.
MetaHeader read_header(std::string_view text, const std::filesystem::path& file) {
    TextCursor cursor(text, file);
    MetaHeader header{file, {}, 0, 1};
    while (auto line = cursor.next_line()) {
        if (trim(*line).empty()) continue;
        const std::size_t equals = line->find('=');
        if (equals == std::string_view::npos) {
            throw InputError(cursor.here(), "'" + std::string(trim(*line)) + "' is not a header line",
                             "'Key = Value'");
        }
        const std::string key = to_lower(trim(line->substr(0, equals)));
        header.keys[key] = {std::string(trim(line->substr(equals + 1))), cursor.line()};
        if (key == "elementdatafile") break;
    }
    header.data_offset = cursor.offset();
    header.end_line = cursor.line();
    if (header.keys.empty() || !header.find("ndims")) {
        throw InputError(at_line(file, 1), "not a MetaImage header", "'NDims = 3' and friends");
    }
    return header;
}

ValueType meta_type(const MetaHeader& header) {
    const auto& v = header.require("elementtype", "ElementType = MET_UCHAR, MET_SHORT, ...");
    for (const auto& entry : kMetaTypeNames) {
        if (entry.name == v.value) return entry.type;
    }
    throw InputError(header.at(v), "unsupported ElementType '" + v.value + "'",
                     "MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_INT, MET_UINT, MET_FLOAT "
                     "or MET_DOUBLE");
}

// Values for the first `dims` axes, the rest padded with `fill`.
std::vector<double> axis_values(const MetaHeader& header, const MetaValue& v, int dims, double fill) {
    const auto words = split_words(v.value);
    if (words.size() < std::size_t(dims)) {
        throw InputError(header.at(v), "too few numbers", std::to_string(dims) + ", one per axis");
    }
    auto values = parse_reals({words.begin(), words.begin() + dims}, header.at(v), "value");
    values.resize(3, fill);
    return values;
}

NodeCounts meta_dims(const MetaHeader& header, int& dims) {
    const auto& nd = header.require("ndims", "NDims = 3");
    dims = int(parse_integer(nd.value, header.at(nd), "NDims"));
    if (dims < 1 || dims > 3) throw InputError(header.at(nd), "NDims = " + nd.value, "1, 2 or 3");
    const auto& size = header.require("dimsize", "DimSize = nx ny nz");
    auto words = split_words(size.value);
    if (words.size() != std::size_t(dims)) {
        throw InputError(header.at(size), "DimSize has " + std::to_string(words.size()) + " numbers",
                         std::to_string(dims) + ", one per axis");
    }
    while (words.size() < 3) words.push_back("1");
    return parse_node_counts(words, header.at(size), "DimSize");
}

void check_no_rotation(const MetaHeader& header) {
    for (const char* key : {"transformmatrix", "rotation", "orientation"}) {
        const auto* v = header.find(key);
        if (!v) continue;
        const auto m = parse_reals(split_words(v->value), header.at(*v), key);
        const std::size_t n = m.size() == 9 ? 3 : m.size() == 4 ? 2 : m.size() == 1 ? 1 : 0;
        for (std::size_t i = 0; i < m.size(); ++i) {
            if (n == 0 || m[i] != (i % (n + 1) == 0 ? 1.0 : 0.0)) {
                throw InputError(header.at(*v), "the image is rotated or flipped",
                                 "an identity " + std::string(key));
            }
        }
    }
}

struct MetaGeometry {
    std::vector<double> origin, spacing;
};

MetaGeometry meta_geometry(const MetaHeader& header, int dims) {
    check_no_rotation(header);
    std::vector<double> origin(3, 0.0), spacing(3, 1.0);
    for (const char* key : {"offset", "origin", "position"}) {
        if (const auto* v = header.find(key)) origin = axis_values(header, *v, dims, 0.0);
    }
    // MetaIO takes the element size as the spacing when no spacing is given.
    for (const char* key : {"elementsize", "elementspacing"}) {
        if (const auto* v = header.find(key)) spacing = axis_values(header, *v, dims, 1.0);
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (!(spacing[axis] > 0.0)) {
            throw InputError(at_line(header.file, header.end_line), "ElementSpacing must be positive",
                             "steps > 0");
        }
    }
    return {origin, spacing};
}

// Allocated only once the data has shown that DimSize fits the file.
std::array<std::vector<double>, 3> meta_planes(const MetaGeometry& g, const NodeCounts& n) {
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) planes[axis] = uniform_planes(n.n[axis], g.origin[axis], g.spacing[axis]);
    return planes;
}

std::string meta_stored_data(const MetaHeader& header, std::string_view text, std::uint64_t raw_size,
                             bool compressed) {
    const auto& file = header.require("elementdatafile", "ElementDataFile = LOCAL or a file name");
    std::int64_t skip = 0;
    if (const auto* v = header.find("headersize")) {
        skip = parse_integer(v->value, header.at(*v), "HeaderSize");
        if (skip < -1 || (skip == -1 && compressed)) {
            throw InputError(header.at(*v), "HeaderSize = " + v->value, "-1 (uncompressed) or >= 0");
        }
    }
    if (file.value == "LOCAL") {
        const std::string_view rest = text.substr(header.data_offset);
        if (skip < 0) {
            require_bytes(raw_size, rest.size(), header.at(file), "the data");
            return std::string(rest.substr(rest.size() - raw_size));
        }
        require_bytes(std::uint64_t(skip), rest.size(), header.at(file), "HeaderSize");
        return std::string(rest.substr(std::size_t(skip)));
    }
    if (file.value == "LIST" || file.value.find('%') != std::string::npos) {
        throw InputError(header.at(file), "multi-file data is not supported", "one data file");
    }
    return read_data_file(header.file.parent_path() / file.value, skip, raw_size, header.at(file));
}

}  // namespace

RectilinearGrid read_metaimage(const std::filesystem::path& path) {
    const std::string text = read_file_bytes(path);
    const MetaHeader header = read_header(text, path);
    if (const auto* v = header.find("objecttype"); v && to_lower(v->value) != "image") {
        throw InputError(header.at(*v), "ObjectType = " + v->value, "Image");
    }
    if (const auto* v = header.find("elementnumberofchannels"); v && v->value != "1") {
        throw InputError(header.at(*v), "ElementNumberOfChannels = " + v->value, "1 (scalars)");
    }
    int dims = 3;
    const NodeCounts counts = meta_dims(header, dims);
    const ValueType type = meta_type(header);
    const bool msb = header.flag("elementbyteordermsb") || header.flag("binarydatabyteordermsb");
    const bool compressed = header.flag("compresseddata");
    const bool binary = !header.find("binarydata") || header.flag("binarydata");
    const MetaGeometry geometry = meta_geometry(header, dims);
    const std::string stored =
        meta_stored_data(header, text, counts.node_count * value_size(type), compressed);
    const BlockEncoding encoding = compressed ? BlockEncoding::Compressed
                                   : binary   ? BlockEncoding::Raw
                                              : BlockEncoding::Text;
    std::vector<VolumeArray> arrays;
    arrays.push_back({std::string(kDefaultFieldName),
                      decode_block(stored, counts.node_count, type, msb ? ByteOrder::Big : ByteOrder::Little,
                                   encoding, header.at(header.require("elementdatafile", "")))});
    return assemble_grid(meta_planes(geometry, counts), std::move(arrays), in_file(path));
}

}  // namespace hexray

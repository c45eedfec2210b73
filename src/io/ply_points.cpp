// PLY point clouds (see point_cloud_file.h): the header, then the vertex
// element's x, y, z and one scalar property, ascii or binary.

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/error.h"
#include "io/point_cloud_file.h"
#include "io/volume/text_header.h"  // read_file_bytes, file_size_of

namespace hexray {
namespace {

enum class PlyFormat { ascii, little, big };

struct PlyProperty {
    std::string name;
    std::size_t size = 0;  // bytes: 1, 2, 4 or 8
    bool is_float = false, is_signed = false, is_list = false;
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
    std::size_t record_size() const {
        std::size_t s = 0;
        for (const PlyProperty& p : properties) s += p.size;
        return s;
    }
};

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    std::size_t data_offset = 0;  // the byte after end_header's line
    std::uint32_t lines = 0;      // header lines, for ascii line numbers
};

std::optional<PlyProperty> scalar_type(const std::string& t) {
    static const std::pair<const char*, PlyProperty> kTypes[] = {
        {"char", {"", 1, false, true}},   {"int8", {"", 1, false, true}},    {"uchar", {"", 1, false, false}},
        {"uint8", {"", 1, false, false}}, {"short", {"", 2, false, true}},   {"int16", {"", 2, false, true}},
        {"ushort", {"", 2, false, false}}, {"uint16", {"", 2, false, false}}, {"int", {"", 4, false, true}},
        {"int32", {"", 4, false, true}},  {"uint", {"", 4, false, false}},   {"uint32", {"", 4, false, false}},
        {"float", {"", 4, true, true}},   {"float32", {"", 4, true, true}},  {"double", {"", 8, true, true}},
        {"float64", {"", 8, true, true}},
    };
    for (const auto& [name, type] : kTypes)
        if (t == name) return type;
    return std::nullopt;
}

PlyProperty parse_property(const std::filesystem::path& path, std::uint32_t line, std::istringstream& words) {
    std::string type;
    words >> type;
    PlyProperty p;
    if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        if (!scalar_type(count_type) || !scalar_type(item_type))
            throw InputError(SourceLocation(path, line), "a list property of unknown type",
                             "PLY scalar types such as uchar and int");
        p.is_list = true;
        return p;
    }
    const auto scalar = scalar_type(type);
    if (!scalar)
        throw InputError(SourceLocation(path, line), "unknown property type '" + type + "'",
                         "char, uchar, short, ushort, int, uint, float or double");
    p = *scalar;
    words >> p.name;
    return p;
}

PlyHeader parse_header(const std::filesystem::path& path, std::string_view bytes) {
    PlyHeader h;
    std::size_t at = 0;
    for (std::uint32_t line = 1;; ++line) {
        const std::size_t end = bytes.find('\n', at);
        if (end == std::string::npos)
            throw InputError(SourceLocation(path, line), "the header has no end_header line", "a PLY header");
        std::string text(bytes.substr(at, end - at));
        at = end + 1;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        std::istringstream words(text);
        std::string key;
        words >> key;
        if (line == 1) {
            if (key != "ply") throw InputError(SourceLocation(path, 1), "not a PLY file", "'ply' on the first line");
            continue;
        }
        if (key == "format") {
            std::string f;
            words >> f;
            if (f == "ascii") h.format = PlyFormat::ascii;
            else if (f == "binary_little_endian") h.format = PlyFormat::little;
            else if (f == "binary_big_endian") h.format = PlyFormat::big;
            else throw InputError(SourceLocation(path, line), "unknown format '" + f + "'",
                                  "ascii, binary_little_endian or binary_big_endian");
        } else if (key == "element") {
            PlyElement e;
            long long count = -1;
            words >> e.name >> count;
            if (!words || count < 0)
                throw InputError(SourceLocation(path, line), "an element without a count", "element NAME COUNT");
            e.count = static_cast<std::size_t>(count);
            h.elements.push_back(e);
        } else if (key == "property") {
            if (h.elements.empty())
                throw InputError(SourceLocation(path, line), "a property before any element", "element NAME COUNT first");
            h.elements.back().properties.push_back(parse_property(path, line, words));
        } else if (key == "end_header") {
            h.data_offset = at;
            h.lines = line;
            return h;
        } else if (key != "comment" && key != "obj_info" && !key.empty()) {
            throw InputError(SourceLocation(path, line), "unknown header line '" + key + "'",
                             "format, element, property, comment or end_header");
        }
    }
}

double binary_value(const char* at, const PlyProperty& p, bool swap) {
    unsigned char raw[8];
    std::memcpy(raw, at, p.size);
    if (swap) std::reverse(raw, raw + p.size);
    switch (p.size) {
        case 1: return p.is_signed ? double(static_cast<std::int8_t>(raw[0])) : double(raw[0]);
        case 2: {
            std::uint16_t v;
            std::memcpy(&v, raw, 2);
            return p.is_signed ? double(static_cast<std::int16_t>(v)) : double(v);
        }
        case 4: {
            if (p.is_float) {
                float f;
                std::memcpy(&f, raw, 4);
                return f;
            }
            std::uint32_t v;
            std::memcpy(&v, raw, 4);
            return p.is_signed ? double(static_cast<std::int32_t>(v)) : double(v);
        }
        default: {
            double d;
            std::memcpy(&d, raw, 8);
            return d;
        }
    }
}

// The vertex element's properties the splat reads: x, y, z, the field.
std::array<std::size_t, 4> wanted_properties(const std::filesystem::path& path, const PlyElement& vertex,
                                             const std::string& field) {
    std::array<std::size_t, 4> index{};
    const std::array<std::string, 4> names{"x", "y", "z", field};
    for (std::size_t w = 0; w < 4; ++w) {
        const auto found = std::find_if(vertex.properties.begin(), vertex.properties.end(),
                                        [&](const PlyProperty& p) { return p.name == names[w]; });
        if (found == vertex.properties.end()) {
            std::string listed;
            for (const PlyProperty& p : vertex.properties) listed += (listed.empty() ? "" : ", ") + p.name;
            throw InputError(SourceLocation(path), "the vertex element has no property '" + names[w] +
                                                       "' (it has " + listed + ")",
                             w < 3 ? "properties x, y and z" : "a vertex property named by --field");
        }
        index[w] = static_cast<std::size_t>(found - vertex.properties.begin());
    }
    for (const PlyProperty& p : vertex.properties)
        if (p.is_list)
            throw InputError(SourceLocation(path), "the vertex element has a list property '" + p.name + "'",
                             "scalar vertex properties (a point cloud)");
    return index;
}

// The vertex records, read a block at a time from `offset` of the open
// file (of `file_size` bytes): a cloud is never in memory twice, nor its
// bytes in fresh pages (a 16 MB cloud's copy cost a zero-fill and a pass).
class VertexBlocks {
public:
    VertexBlocks(std::ifstream& in, std::uint64_t offset, std::size_t record) : in_(in), record_(record) {
        in_.seekg(static_cast<std::streamoff>(offset));
        buffer_.resize(std::max<std::size_t>(1, kBlockBytes / record) * record);
    }
    /// The next `count` (at most block_records()) records' bytes.
    const char* next(const std::filesystem::path& path, std::size_t count) {
        in_.read(buffer_.data(), static_cast<std::streamsize>(count * record_));
        if (static_cast<std::size_t>(in_.gcount()) != count * record_)
            throw InputError(SourceLocation(path), "cannot read the file", "a readable PLY file");
        return buffer_.data();
    }
    std::size_t block_records() const { return buffer_.size() / record_; }

private:
    static constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
    std::ifstream& in_;
    std::size_t record_;
    std::vector<char> buffer_;
};

SplatPoints read_binary_vertices(const std::filesystem::path& path, std::ifstream& in, std::uint64_t file_size,
                                 std::size_t offset, const PlyElement& vertex, const std::array<std::size_t, 4>& wanted,
                                 bool swap) {
    std::vector<std::size_t> starts(vertex.properties.size(), 0);
    for (std::size_t p = 1; p < starts.size(); ++p) starts[p] = starts[p - 1] + vertex.properties[p - 1].size;
    const std::size_t record = vertex.record_size();
    if (file_size < offset || (file_size - offset) / record < vertex.count)
        throw InputError(SourceLocation::at_byte(path, file_size),
                         "the file ends inside the vertex data",
                         std::to_string(vertex.count) + " vertices of " + std::to_string(record) + " bytes");
    SplatPoints points;
    points.positions.reserve(vertex.count);
    points.values.reserve(vertex.count);
    // The common cloud (float x, y, z and value, in this machine's order):
    // straight loads, not binary_value's per-property dispatch.
    const bool all_native_floats = !swap && std::all_of(wanted.begin(), wanted.end(), [&](std::size_t w) {
        return vertex.properties[w].is_float && vertex.properties[w].size == 4;
    });
    VertexBlocks blocks(in, offset, record);
    for (std::size_t done = 0; done < vertex.count;) {
        const std::size_t count = std::min(blocks.block_records(), vertex.count - done);
        const char* block = blocks.next(path, count);
        // Grown a block at a time, so that the zeros resize writes are still
        // in the cache when the values overwrite them.
        points.positions.resize(done + count);
        points.values.resize(done + count);
        glm::dvec3* const position = points.positions.data() + done;
        float* const value = points.values.data() + done;
        for (std::size_t v = 0; v < count; ++v) {
            const char* at = block + v * record;
            double got[4];
            if (all_native_floats) {
                for (std::size_t w = 0; w < 4; ++w) {
                    float f;
                    std::memcpy(&f, at + starts[wanted[w]], 4);
                    got[w] = f;
                }
            } else {
                for (std::size_t w = 0; w < 4; ++w)
                    got[w] = binary_value(at + starts[wanted[w]], vertex.properties[wanted[w]], swap);
            }
            position[v] = {got[0], got[1], got[2]};
            value[v] = static_cast<float>(got[3]);
        }
        done += count;
    }
    return points;
}

// The bytes up to and including the header's end_header line (its first
// word, as parse_header reads lines), or the whole file where there is
// none; read in growing pieces, since a binary cloud's header is all that
// is wanted as text.
std::string read_header_bytes(const std::filesystem::path& path, std::ifstream& in) {
    std::string head;
    std::size_t scanned = 0;  // lines before this offset hold no end_header
    for (std::size_t piece = std::size_t{1} << 12;; piece *= 2) {
        const std::size_t had = head.size();
        head.resize(had + piece);
        in.read(head.data() + had, static_cast<std::streamsize>(piece));
        head.resize(had + static_cast<std::size_t>(in.gcount()));
        for (std::size_t end; (end = head.find('\n', scanned)) != std::string::npos; scanned = end + 1) {
            std::istringstream words(head.substr(scanned, end - scanned));
            std::string key;
            if (words >> key && key == "end_header") return head;
        }
        if (!in) {
            if (in.bad()) throw InputError(SourceLocation(path), "cannot read the file", "a readable PLY file");
            return head;
        }
    }
}

SplatPoints read_ascii_vertices(const std::filesystem::path& path, const std::string& bytes, const PlyHeader& h,
                                std::size_t skip_lines, const PlyElement& vertex,
                                const std::array<std::size_t, 4>& wanted) {
    std::istringstream in(bytes.substr(h.data_offset));
    std::string line;
    std::uint32_t number = h.lines;
    for (std::size_t s = 0; s < skip_lines; ++s, ++number)
        if (!std::getline(in, line))  // a count in the header beyond the file: stop, never loop on
            throw InputError(SourceLocation(path, number), "the file ends before the vertex element",
                             "the lines of every element the header lists before vertex");
    SplatPoints points;
    for (std::size_t v = 0; v < vertex.count; ++v) {
        ++number;
        if (!std::getline(in, line))
            throw InputError(SourceLocation(path, number), "the file ends after " + std::to_string(v) + " vertices",
                             std::to_string(vertex.count) + " vertex lines");
        std::istringstream words(line);
        std::vector<double> row(vertex.properties.size());
        for (double& value : row)
            if (!(words >> value))
                throw InputError(SourceLocation(path, number), "a vertex line of too few numbers or a non-number",
                                 std::to_string(vertex.properties.size()) + " numbers");
        points.positions.emplace_back(row[wanted[0]], row[wanted[1]], row[wanted[2]]);
        points.values.push_back(static_cast<float>(row[wanted[3]]));
    }
    return points;
}

}  // namespace

SplatPoints read_ply_points(const std::filesystem::path& path, const std::string& field) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(SourceLocation(path), "cannot open the file", "a readable PLY file");
    const PlyHeader h = parse_header(path, read_header_bytes(path, in));
    std::size_t offset = h.data_offset, skip_lines = 0;
    for (const PlyElement& e : h.elements) {
        if (e.name == "vertex") {
            const auto wanted = wanted_properties(path, e, field);
            if (h.format == PlyFormat::ascii)
                return read_ascii_vertices(path, read_file_bytes(path), h, skip_lines, e, wanted);
            const bool swap = (h.format == PlyFormat::big) != (std::endian::native == std::endian::big);
            in.clear();
            return read_binary_vertices(path, in, file_size_of(path), offset, e, wanted, swap);
        }
        if (std::any_of(e.properties.begin(), e.properties.end(), [](const PlyProperty& p) { return p.is_list; }))
            throw InputError(SourceLocation(path), "element '" + e.name + "' with a list property comes before vertex",
                             "the vertex element first, or elements of scalar properties before it");
        offset += e.count * e.record_size();
        skip_lines += e.count;
    }
    throw InputError(SourceLocation(path), "no vertex element", "element vertex COUNT with properties x, y, z");
}

}  // namespace hexray

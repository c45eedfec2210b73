#include "io/volume/viper.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "io/volume/file_output.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"

namespace hexray {
namespace {

const NamedField& field_to_write(const RectilinearGrid& grid, const VolumeWriteOptions& options,
                                 const SourceLocation& target) {
    if (options.encoding != VolumeEncoding::Default && options.encoding != VolumeEncoding::Ascii)
        throw InputError(target, "VIPER files are text only", "the default or ascii encoding");
    if (options.fields.size() > 1)
        throw InputError(target, "VIPER holds one field, " + std::to_string(options.fields.size()) + " were asked for",
                         "a single field");
    if (grid.fields().empty()) throw InputError(target, "the grid has no field to write", "a field");
    if (options.fields.empty()) return grid.fields().front();
    try {
        return grid.field(options.fields.front());
    } catch (const InputError& e) {
        throw InputError(target, std::string("cannot write: ") + e.what());
    }
}

std::optional<float> largest_valid(const RectilinearGrid& grid, const NamedField& field) {
    std::optional<float> largest;
    for (std::size_t n = 0; n < field.values.size(); ++n)
        if (grid.is_valid(n) && std::isfinite(field.values[n]) && (!largest || field.values[n] > *largest))
            largest = field.values[n];
    return largest;
}

void append_line(std::string& out, double value) {
    char buffer[64];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
    out += '\n';
}

std::vector<double> read_reals(TextCursor& in, std::size_t count, std::string_view what) {
    std::vector<double> values(count);
    for (std::size_t n = 0; n < count; ++n) {
        const std::string_view token = in.next_token();
        if (token.empty())
            throw InputError(in.here(), "the file ends after " + std::to_string(n) + " " + std::string(what),
                             std::to_string(count) + " " + std::string(what));
        values[n] = parse_real(token, in.here(), what);
    }
    return values;
}

}  // namespace

float viper_flag_value(std::optional<float> largest) {
    if (!largest) return 1.0f;
    return *largest > 0.0f ? 2.0f * *largest : *largest + 1.0f;
}

void write_viper(const std::filesystem::path& path, const RectilinearGrid& grid, const VolumeWriteOptions& options) {
    const SourceLocation target = in_file(path);
    const NamedField& field = field_to_write(grid, options, target);
    const float flag = viper_flag_value(largest_valid(grid, field));
    if (!std::isfinite(flag))
        throw InputError(target, "twice the largest value is beyond float's range, so VIPER has no flag value",
                         "values below 1.7e38");
    const GridDims d = grid.dims();
    std::string text = std::to_string(d.nx) + " " + std::to_string(d.ny) + " " + std::to_string(d.nz) + "\n1\n";
    text.reserve(text.size() + 12 * (grid.node_count() + d.nx + d.ny + d.nz));
    append_line(text, flag);
    for (int axis = 0; axis < 3; ++axis)
        for (double plane : grid.planes(axis)) append_line(text, plane);
    char buffer[64];
    for (std::size_t n = 0; n < field.values.size(); ++n) {
        const bool empty = !grid.is_valid(n) || !std::isfinite(field.values[n]);
        text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, empty ? flag : field.values[n]).ptr);
        text += '\n';
    }
    save_file(path, {text});
}

RectilinearGrid read_viper(const std::filesystem::path& path) {
    const std::string bytes = read_file_bytes(path);
    TextCursor in(bytes, path);
    const auto dims_line = in.next_line();
    if (!dims_line) throw InputError(in_file(path), "the file is empty", "the node counts NX NY NZ");
    const NodeCounts counts = parse_node_counts(split_words(*dims_line), in.here(), "the node counts");
    // Every value takes at least two bytes ("0\n"): a header promising more
    // than the file holds is refused before anything is allocated.
    require_bytes(2 * (counts.node_count + counts.n[0] + counts.n[1] + counts.n[2]), bytes.size() - in.offset(),
                  in.here(), "the planes and data");
    const std::string_view mapped_token = in.next_token();
    const std::int64_t mapped = parse_integer(mapped_token, in.here(), "the mapped-grid flag");
    if (mapped != 0 && mapped != 1)
        throw InputError(in.here(), "the mapped-grid flag is " + std::to_string(mapped), "1 (mapped) or 0");
    std::optional<float> flag;
    if (mapped == 1) flag = static_cast<float>(read_reals(in, 1, "flag value").front());
    std::array<std::vector<double>, 3> planes;
    static constexpr const char* kPlanes[] = {"x planes", "y planes", "z planes"};
    for (int axis = 0; axis < 3; ++axis) planes[axis] = read_reals(in, counts.n[axis], kPlanes[axis]);
    const std::vector<double> data = read_reals(in, counts.node_count, "data values");
    if (!in.next_token().empty())
        throw InputError(in.here(), "more values follow the data", "the file's end after the data");
    VolumeArray values{std::string(kDefaultFieldName), std::vector<float>(data.size())};
    for (std::size_t n = 0; n < data.size(); ++n) {
        const float v = static_cast<float>(data[n]);
        values.values[n] = flag && v == *flag ? std::numeric_limits<float>::quiet_NaN() : v;
    }
    std::vector<VolumeArray> arrays;
    arrays.push_back(std::move(values));
    return assemble_grid(std::move(planes), std::move(arrays), in_file(path));
}

}  // namespace hexray

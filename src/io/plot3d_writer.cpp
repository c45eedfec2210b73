#include "io/plot3d_writer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

namespace hexray {
namespace {

constexpr std::size_t kAsciiValuesPerLine = 6;
constexpr std::size_t kChunkValues = 8192;  // values encoded at a time, so no array is copied whole
constexpr std::uint64_t kMaxInt32 = static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());

/// Writes PLOT3D records to a stream in one layout: Fortran record markers
/// (or none) around binary values, or the same values as text.
class RecordWriter {
public:
    RecordWriter(std::ostream& out, const Plot3dWriteOptions& options, const std::filesystem::path& path)
        : out_(out), options_(options), path_(path) {}

    std::size_t real_size() const { return options_.float64 ? 8 : 4; }

    /// Starts a record of `bytes` bytes of binary values.
    void begin_record(std::uint64_t bytes) {
        if (options_.ascii || !options_.record_markers) return;
        if (bytes > kMaxInt32)
            throw InputError(
                SourceLocation(path_),
                "a record of " + std::to_string(bytes) + " bytes is too large for 4-byte record markers",
                "a smaller block, or no record markers");
        record_bytes_ = bytes;
        write_marker();
    }
    void end_record() {
        if (options_.ascii || !options_.record_markers) return;
        write_marker();
    }

    void ints(std::span<const std::int32_t> values, std::size_t per_line = kAsciiValuesPerLine) {
        if (options_.ascii) {
            for (std::size_t n = 0; n < values.size(); ++n) text_value(values[n], n, values.size(), per_line);
            return;
        }
        std::vector<double> widened(values.begin(), values.end());
        write_bytes(encode_doubles(widened, ValueType::Int32, options_.byte_order, SourceLocation(path_)));
    }

    /// `count` reals, value(n) giving the n-th; each array starts a new line in text.
    template <typename ValueAt>
    void reals(std::size_t count, ValueAt value) {
        std::vector<double> chunk;
        chunk.reserve(std::min(count, kChunkValues));
        for (std::size_t start = 0; start < count; start += kChunkValues) {
            const std::size_t end = std::min(count, start + kChunkValues);
            chunk.clear();
            for (std::size_t n = start; n < end; ++n) chunk.push_back(static_cast<double>(value(n)));
            if (options_.ascii) {
                for (std::size_t n = start; n < end; ++n) text_real(chunk[n - start], n, count);
            } else {
                write_bytes(encode_doubles(chunk, options_.float64 ? ValueType::Float64 : ValueType::Float32,
                                           options_.byte_order, SourceLocation(path_)));
            }
        }
    }

private:
    void write_marker() {
        std::vector<std::byte> marker;
        append_unsigned(marker, record_bytes_, 4, options_.byte_order);
        write_bytes(marker);
    }
    void write_bytes(const std::vector<std::byte>& bytes) {
        out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }

    // Values on a line are separated by one space; a line ends after
    // `per_line` values and at the end of each array.
    template <typename T>
    void text_value(T value, std::size_t n, std::size_t count, std::size_t per_line) {
        std::array<char, 32> text{};
        const auto written = std::to_chars(text.data(), text.data() + text.size(), value);
        if (n % per_line != 0) out_.put(' ');
        out_.write(text.data(), written.ptr - text.data());
        if ((n + 1) % per_line == 0 || n + 1 == count) out_.put('\n');
    }
    // The shortest text that reads back to the stored precision.
    void text_real(double value, std::size_t n, std::size_t count) {
        if (options_.float64)
            text_value(value, n, count, kAsciiValuesPerLine);
        else
            text_value(static_cast<float>(value), n, count, kAsciiValuesPerLine);
    }

    std::ostream& out_;
    const Plot3dWriteOptions& options_;
    const std::filesystem::path& path_;
    std::uint64_t record_bytes_ = 0;
};

std::int32_t checked_dimension(std::size_t n, const std::filesystem::path& path) {
    if (n > kMaxInt32)
        throw InputError(SourceLocation(path), "dimension " + std::to_string(n) + " is too large for PLOT3D",
                         "at most " + std::to_string(kMaxInt32) + " nodes along an axis");
    return static_cast<std::int32_t>(n);
}

/// [nblocks] then every block's (ni nj nk), the start of grid and Q files alike.
void write_dims_header(RecordWriter& writer, const std::vector<GridDims>& dims,
                       const Plot3dWriteOptions& options, const std::filesystem::path& path) {
    if (options.multi_block) {
        const std::array<std::int32_t, 1> count{checked_dimension(dims.size(), path)};
        writer.begin_record(4);
        writer.ints(count);
        writer.end_record();
    }
    std::vector<std::int32_t> all;
    for (const GridDims& d : dims)
        for (std::size_t n : {d.nx, d.ny, d.nz}) all.push_back(checked_dimension(n, path));
    writer.begin_record(4 * all.size());
    writer.ints(all, 3);  // one block's dims per line in text
    writer.end_record();
}

void check_block_count(std::size_t count, const Plot3dWriteOptions& options, const char* what) {
    if (count == 0) throw std::invalid_argument(std::string("write_plot3d_") + what + ": no blocks to write");
    if (count > 1 && !options.multi_block)
        throw std::invalid_argument(std::string("write_plot3d_") + what + ": " + std::to_string(count) +
                                    " blocks need the multi-block layout");
}

/// Opens the temporary file, lets `body` write the records, and checks the
/// stream, so every failure names the target rather than the temporary.
template <typename Body>
void write_records(const std::filesystem::path& path, const Plot3dWriteOptions& options, Body body) {
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, options.ascii ? std::ios::trunc : std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(SourceLocation(path), "cannot create the file");
        RecordWriter writer(out, options, path);
        body(writer);
        out.close();
        if (!out) throw InputError(SourceLocation(path), "writing the file failed");
    });
}

void write_grid_block(RecordWriter& writer, const CurvilinearGrid& grid, const Plot3dWriteOptions& options) {
    const std::size_t n = grid.node_count();
    const std::vector<glm::dvec3>& points = grid.points();
    writer.begin_record(3 * n * writer.real_size() + (options.iblank ? 4 * n : 0));
    for (int axis = 0; axis < 3; ++axis)
        writer.reals(n, [&](std::size_t node) { return points[node][axis]; });
    if (options.iblank) {
        std::vector<std::int32_t> iblank = grid.iblank();
        if (iblank.empty()) iblank.assign(n, 1);
        writer.ints(iblank);
    }
    writer.end_record();
}

void check_solution_sizes(const FlowSolution& solution) {
    const std::size_t n = solution.dims.nx * solution.dims.ny * solution.dims.nz;
    for (const auto* values : {&solution.density, &solution.momentum_x, &solution.momentum_y,
                               &solution.momentum_z, &solution.energy})
        if (values->size() != n)
            throw std::invalid_argument("write_plot3d_solution: a Q array holds " +
                                        std::to_string(values->size()) + " values for " + std::to_string(n) +
                                        " nodes");
}

void write_solution_block(RecordWriter& writer, const FlowSolution& solution) {
    const FlowConditions& c = solution.conditions;
    const std::array<double, 4> header{c.mach, c.alpha, c.reynolds, c.time};
    writer.begin_record(4 * writer.real_size());
    writer.reals(header.size(), [&](std::size_t n) { return header[n]; });
    writer.end_record();

    const std::size_t n = solution.density.size();
    writer.begin_record(5 * n * writer.real_size());
    for (const auto* values : {&solution.density, &solution.momentum_x, &solution.momentum_y,
                               &solution.momentum_z, &solution.energy})
        writer.reals(n, [&](std::size_t node) { return (*values)[node]; });
    writer.end_record();
}

}  // namespace

void write_plot3d_grid(const std::filesystem::path& path, std::span<const CurvilinearGrid> blocks,
                       const Plot3dWriteOptions& options) {
    check_block_count(blocks.size(), options, "grid");
    std::vector<GridDims> dims;
    for (const auto& grid : blocks) dims.push_back(grid.dims());
    write_records(path, options, [&](RecordWriter& writer) {
        write_dims_header(writer, dims, options, path);
        for (const auto& grid : blocks) write_grid_block(writer, grid, options);
    });
}

void write_plot3d_solution(const std::filesystem::path& path, std::span<const FlowSolution> blocks,
                           const Plot3dWriteOptions& options) {
    check_block_count(blocks.size(), options, "solution");
    std::vector<GridDims> dims;
    for (const auto& solution : blocks) {
        check_solution_sizes(solution);
        dims.push_back(solution.dims);
    }
    write_records(path, options, [&](RecordWriter& writer) {
        write_dims_header(writer, dims, options, path);
        for (const auto& solution : blocks) write_solution_block(writer, solution);
    });
}

}  // namespace hexray

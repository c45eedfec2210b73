#include "io/memory_estimate.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>

#include "core/file_extension.h"
#include "io/plot3d/ascii_reader.h"

namespace hexray {
namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kBinaryGridFileBytesPerNode = 12;
constexpr std::uint64_t kTextGridFileBytesPerNode = 6;
constexpr std::uint64_t kBinarySolutionFileBytesPerNode = 20;
constexpr std::uint64_t kTextSolutionFileBytesPerNode = 10;

bool file_looks_like_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char start[16] = {};
    in.read(start, sizeof start);
    return plot3d::looks_like_text(std::string_view(start, static_cast<std::size_t>(in.gcount())));
}

std::uint64_t solution_file_nodes(const std::filesystem::path& solution) {
    return size_of_file(solution) /
           (file_looks_like_text(solution) ? kTextSolutionFileBytesPerNode : kBinarySolutionFileBytesPerNode);
}

}  // namespace

void MemoryEstimate::add(std::string what, std::uint64_t part_bytes) {
    bytes = saturating_add(bytes, part_bytes);
    parts.push_back({std::move(what), part_bytes});
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > kUnlimited - b ? kUnlimited : a + b; }

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b) {
    if (a == 0 || b == 0) return 0;
    return a > kUnlimited / b ? kUnlimited : a * b;
}

std::uint64_t node_count(const GridDims& d) { return saturating_multiply(saturating_multiply(d.nx, d.ny), d.nz); }

std::uint64_t size_of_file(const std::filesystem::path& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    return ec ? 0 : static_cast<std::uint64_t>(size);
}

std::uint64_t grid_file_nodes(const std::filesystem::path& grid) {
    const std::string ext = lower_extension(grid);
    const bool text = ext == ".vtk" || ext == ".vts" || file_looks_like_text(grid);
    return size_of_file(grid) / (text ? kTextGridFileBytesPerNode : kBinaryGridFileBytesPerNode);
}

void add_grid_file(MemoryEstimate& estimate, const std::filesystem::path& grid) {
    estimate.add("grid file " + grid.string(), size_of_file(grid));
    estimate.add("grid nodes of " + grid.string(), saturating_multiply(grid_file_nodes(grid), kGridBytesPerNode));
}

void add_solution_file(MemoryEstimate& estimate, const std::filesystem::path& solution) {
    estimate.add("solution file " + solution.string(), size_of_file(solution));
    estimate.add("solution values of " + solution.string(),
                 saturating_multiply(solution_file_nodes(solution), kSolutionBytesPerNode));
}

}  // namespace hexray

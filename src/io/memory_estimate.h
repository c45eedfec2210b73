#pragma once
// An upper bound on the memory some work needs, with its parts, made before
// anything is loaded (`--max-memory`, app/memory_budget.h). Each scene object
// kind adds its own parts from its description (io/scene_description.h); the
// helpers here size what several of them and `hexray info` share: PLOT3D and
// VTK grid files and Q files, counted in their densest layout.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "grid/rectilinear_grid.h"  // GridDims

namespace hexray {

struct MemoryEstimate {
    struct Part {
        std::string what;
        std::uint64_t bytes = 0;
    };
    std::uint64_t bytes = 0;  // saturates instead of wrapping
    std::vector<Part> parts;
    void add(std::string what, std::uint64_t part_bytes);
};

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b);
std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b);
std::uint64_t node_count(const GridDims& dims);
/// 0 when the file cannot be sized (a missing file is the reader's to report).
std::uint64_t size_of_file(const std::filesystem::path& path);

// A field on a grid is a float per node; deriving one (vorticity's metric
// terms, say) works on doubles beside it: 4 + 3 * 8, rounded up.
inline constexpr std::uint64_t kFieldBytesPerNode = 32;
// A PLOT3D or VTK grid: x, y and z are decoded into three vectors of doubles
// before the dvec3 points are built (48 bytes), then the validity mask (1)
// and iblank (4).
inline constexpr std::uint64_t kGridBytesPerNode = 3 * 8 + 3 * 8 + 1 + 4;
// A Q file keeps its 5 variables as float32.
inline constexpr std::uint64_t kSolutionBytesPerNode = 5 * 4;

/// The most nodes a grid file of this size can hold (binary float32 x, y, z
/// without markers: 12 bytes a node; text, VTK's included: 6).
std::uint64_t grid_file_nodes(const std::filesystem::path& grid);

/// The grid file read whole, and its nodes decoded.
void add_grid_file(MemoryEstimate& estimate, const std::filesystem::path& grid);
/// The Q file read whole, and its values kept (binary float32 is 20 bytes a
/// node, text at least 10).
void add_solution_file(MemoryEstimate& estimate, const std::filesystem::path& solution);

}  // namespace hexray

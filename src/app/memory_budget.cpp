#include "app/memory_budget.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "grid/curvilinear_generators.h"
#include "io/plot3d/ascii_reader.h"
#include "primitives/curvilinear_volume.h"

namespace hexray {
namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

// --- The factors. Each is per node (or per file byte) at the reader's or the
// renderable's peak, with everything counted as alive at once. ---

// A PLOT3D or VTK grid: x, y and z are decoded into three vectors of doubles
// before the dvec3 points are built (48 bytes), then the validity mask (1)
// and iblank (4).
constexpr std::uint64_t kGridBytesPerNode = 3 * 8 + 3 * 8 + 1 + 4;
// The densest grid files: binary float32 x, y, z without markers or iblank
// (12 bytes a node); text at least "0 0 0 " (6).
constexpr std::uint64_t kBinaryGridFileBytesPerNode = 12;
constexpr std::uint64_t kTextGridFileBytesPerNode = 6;
// A Q file keeps its 5 variables as float32; binary float32 is 20 bytes a
// node, text at least 10.
constexpr std::uint64_t kSolutionBytesPerNode = 5 * 4;
constexpr std::uint64_t kBinarySolutionFileBytesPerNode = 20;
constexpr std::uint64_t kTextSolutionFileBytesPerNode = 10;
// A field on a grid is a float per node; deriving one (vorticity's metric
// terms, say) works on doubles beside it: 4 + 3 * 8, rounded up.
constexpr std::uint64_t kFieldBytesPerNode = 32;
// A rectilinear volume's node is a float (4) plus the validity mask (1); its
// file holds a value in as little as one byte (uint8), so each file byte may
// become a node, and the file is read whole first.
constexpr std::uint64_t kVolumeBytesPerNode = 4 + 1;
// A mesh: the text "f 1 2 3\n" is 8 bytes a triangle; assimp's scene and the
// TriangleMesh (positions, normals, indices, per-triangle tables) take a few
// hundred bytes per triangle between them.
constexpr std::uint64_t kMeshBytesPerTriangle = 256;
constexpr std::uint64_t kMeshFileBytesPerTriangle = 8;
// Images: one RGBA float pixel per pixel (glm::vec4).
constexpr std::uint64_t kImageBytesPerPixel = 16;

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > kUnlimited - b ? kUnlimited : a + b; }
std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b) {
    if (a == 0 || b == 0) return 0;
    return a > kUnlimited / b ? kUnlimited : a * b;
}

std::uint64_t node_count(const GridDims& d) {
    return saturating_multiply(saturating_multiply(d.nx, d.ny), d.nz);
}

std::uint64_t size_of_file(const std::filesystem::path& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    return ec ? 0 : static_cast<std::uint64_t>(size);
}

bool file_looks_like_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char start[16] = {};
    in.read(start, sizeof start);
    return plot3d::looks_like_text(std::string_view(start, static_cast<std::size_t>(in.gcount())));
}

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// The most nodes a grid file of this size can hold. VTK structured grids are
// counted as text, their densest form.
std::uint64_t grid_file_nodes(const std::filesystem::path& grid) {
    const std::string ext = lower_extension(grid);
    const bool text = ext == ".vtk" || ext == ".vts" || file_looks_like_text(grid);
    return size_of_file(grid) / (text ? kTextGridFileBytesPerNode : kBinaryGridFileBytesPerNode);
}

std::uint64_t solution_file_nodes(const std::filesystem::path& solution) {
    return size_of_file(solution) /
           (file_looks_like_text(solution) ? kTextSolutionFileBytesPerNode : kBinarySolutionFileBytesPerNode);
}

// The grid file read whole, and its nodes decoded.
void add_grid_file(MemoryEstimate& estimate, const std::filesystem::path& grid) {
    estimate.add("grid file " + grid.string(), size_of_file(grid));
    estimate.add("grid nodes of " + grid.string(), saturating_multiply(grid_file_nodes(grid), kGridBytesPerNode));
}

void add_solution_file(MemoryEstimate& estimate, const std::filesystem::path& solution) {
    estimate.add("solution file " + solution.string(), size_of_file(solution));
    estimate.add("solution values of " + solution.string(),
                 saturating_multiply(solution_file_nodes(solution), kSolutionBytesPerNode));
}

std::optional<GridDims> generator_dims(const SceneObjectInput& object) {
    if (object.dims) return object.dims;
    try {
        return curvilinear_generator(*object.generator).default_dims;
    } catch (const std::invalid_argument&) {
        return std::nullopt;  // an unknown name: read_scene says so
    }
}

// A curvilinear volume: its grid (read or generated), solution, fields, a
// placed copy when it has a transform, and CurvilinearVolume's per-cell tables.
void add_curvilinear(MemoryEstimate& estimate, const SceneObjectInput& object) {
    std::uint64_t nodes = 0;
    if (object.generator) {
        const auto dims = generator_dims(object);
        nodes = dims ? node_count(*dims) : 0;
        estimate.add("generated grid " + *object.generator,
                     saturating_multiply(nodes, kGridBytesPerNode + kSolutionBytesPerNode));
    } else if (object.grid) {
        add_grid_file(estimate, *object.grid);
        nodes = grid_file_nodes(*object.grid);
        if (object.solution) add_solution_file(estimate, *object.solution);
    }
    const std::uint64_t fields = 2 + (object.has_color_field ? 1 : 0);  // the grid's own, field, color_field
    estimate.add("fields", saturating_multiply(nodes, fields * kFieldBytesPerNode));
    if (object.has_transform)
        estimate.add("placed copy", saturating_multiply(nodes, kGridBytesPerNode + fields * kFieldBytesPerNode));
    estimate.add("per-cell tables", saturating_multiply(nodes, CurvilinearVolume::table_bytes_per_cell()));
}

void add_rectilinear(MemoryEstimate& estimate, const SceneObjectInput& object) {
    if (object.generator) {
        const std::uint64_t nodes = node_count(object.dims.value_or(GridDims{64, 64, 64}));
        estimate.add("generated volume " + *object.generator, saturating_multiply(nodes, kVolumeBytesPerNode));
    } else if (object.file) {
        const std::uint64_t size = size_of_file(*object.file);
        estimate.add("volume file " + object.file->string(), saturating_multiply(size, 1 + kVolumeBytesPerNode));
    }
}

void add_mesh(MemoryEstimate& estimate, const SceneObjectInput& object) {
    std::uint64_t triangles = 0;
    if (object.file) {
        estimate.add("mesh file " + object.file->string(), size_of_file(*object.file));
        triangles = size_of_file(*object.file) / kMeshFileBytesPerTriangle;
    } else if (object.shape) {
        const std::uint64_t segments = static_cast<std::uint64_t>(std::clamp(object.segments.value_or(32), 3LL, 4096LL));
        if (*object.shape == "sphere") triangles = segments * segments;  // segments × segments/2 quads
        if (*object.shape == "cylinder") triangles = 4 * segments;
        if (*object.shape == "box" || *object.shape == "plane") triangles = 12;
    }
    estimate.add("mesh triangles", saturating_multiply(triangles, kMeshBytesPerTriangle));
}

}  // namespace

void MemoryEstimate::add(std::string what, std::uint64_t part_bytes) {
    bytes = saturating_add(bytes, part_bytes);
    parts.push_back({std::move(what), part_bytes});
}

std::uint64_t parse_memory_size(std::string_view text) {
    const auto fail = [&]() -> std::uint64_t {
        throw InputError("--max-memory: '" + std::string(text) +
                         "' is not a memory size (expected a positive number of bytes, or with K, M, G or T: 512M, 2G)");
    };
    double number = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error != std::errc() || !(number > 0.0)) return fail();
    std::string unit(end, text.data() + text.size());
    std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::toupper(c); });
    if (unit.ends_with("IB")) unit.resize(unit.size() - 2);
    else if (unit.ends_with("B")) unit.resize(unit.size() - 1);
    static constexpr std::string_view kUnits = "KMGT";
    double scale = 1.0;
    if (unit.size() == 1 && kUnits.find(unit[0]) != std::string_view::npos)
        scale = std::pow(1024.0, static_cast<double>(kUnits.find(unit[0]) + 1));
    else if (!unit.empty())
        return fail();
    const double bytes = std::floor(number * scale);
    if (!(bytes >= 1.0)) return fail();
    return bytes >= 1.8e19 ? kUnlimited : static_cast<std::uint64_t>(bytes);
}

std::uint64_t available_memory() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::uint64_t kilobytes = 0;
    std::string unit;
    while (meminfo >> key >> kilobytes >> unit)
        if (key == "MemAvailable:") return saturating_multiply(kilobytes, 1024);
    return kUnlimited;
}

std::uint64_t memory_limit(const std::optional<std::string>& max_memory) {
    return max_memory ? parse_memory_size(*max_memory) : available_memory();
}

std::string memory_text(std::uint64_t bytes) {
    static constexpr const char* kNames[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = static_cast<double>(bytes) / 1024.0;
    std::size_t unit = 0;
    while (value >= 1024.0 && unit + 1 < std::size(kNames)) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, kNames[unit]);
    return text;
}

MemoryEstimate estimate_info_memory(const std::filesystem::path& grid,
                                    const std::optional<std::filesystem::path>& solution, std::size_t field_count) {
    MemoryEstimate estimate;
    add_grid_file(estimate, grid);
    if (solution) add_solution_file(estimate, *solution);
    estimate.add("fields", saturating_multiply(grid_file_nodes(grid), field_count * kFieldBytesPerNode));
    return estimate;
}

MemoryEstimate estimate_render_memory(const SceneInputs& scene, int width, int height) {
    MemoryEstimate estimate;
    estimate.add("image", saturating_multiply(static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height),
                                              kImageBytesPerPixel));
    for (const SceneObjectInput& object : scene.objects) {
        if (object.type == "curvilinear_volume") add_curvilinear(estimate, object);
        if (object.type == "rectilinear_volume") add_rectilinear(estimate, object);
        if (object.type == "mesh") add_mesh(estimate, object);
    }
    return estimate;
}

void check_memory_budget(const MemoryEstimate& estimate, std::uint64_t limit, const std::filesystem::path& where) {
    if (estimate.bytes <= limit) return;
    throw InputError(SourceLocation(where),
                     "the work needs an estimated " + std::to_string(estimate.bytes) + " bytes (" +
                         memory_text(estimate.bytes) + ") of memory, more than the limit of " +
                         std::to_string(limit) + " bytes (" + memory_text(limit) + ")",
                     "a smaller input, or a larger --max-memory");
}

}  // namespace hexray

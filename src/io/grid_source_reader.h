#pragma once
// Where a structured grid in a scene comes from, for the object kinds drawn
// from one (curvilinear_volume, grid_surface): a PLOT3D grid (and Q
// solution), a VTK structured grid, or one of hexray's generators. The keys
// each source takes are listed here once:
//   every source:  block
//   PLOT3D grid:   grid, solution, byte_order, record_markers, precision, iblank, multi_block, gamma, gas_constant
//   VTK grid:      grid (.vts, .vtk; it holds its own fields)
//   generated:     source = "generate:NAME", dims, gamma, gas_constant
// A key of another source is an error saying it does not apply.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_grid.h"
#include "grid/derived_fields.h"
#include "grid/flow_solution.h"
#include "io/memory_estimate.h"
#include "io/plot3d_file.h"
#include "io/toml_table.h"

namespace hexray {

class GridSourceDescription {
public:
    enum class Kind { plot3d, vtk, generated };

    /// Reads the source's keys and checks every key of `object`: those of
    /// `kind_keys` (the object kind's own) and the source's apply.
    GridSourceDescription(const TomlTable& object, const std::filesystem::path& scene_folder,
                          std::span<const std::string_view> kind_keys);

    struct Loaded {
        std::vector<CurvilinearGrid> blocks;
        std::vector<FlowSolution> solutions;  // empty, or one per block
    };
    /// Reads or generates the grid; InputError at `block` when it names no block.
    Loaded load() const;
    /// Whether block `b` is drawn (`block` names one, or every block).
    bool selects(std::size_t b) const { return block_ < 0 || static_cast<std::size_t>(block_) == b; }

    /// Adds the grid's (and solution's) files or generated nodes; returns the
    /// most nodes the grid can have.
    std::uint64_t estimate_memory(MemoryEstimate& estimate) const;
    void print(toml::table& out) const;

    /// The default field when it is known without loading: "value" for a
    /// generated grid, "density" for PLOT3D (whose grids hold no field).
    std::optional<std::string> default_field() const;
    /// Gives `grid` the field `name` (none when empty): its own, or derived
    /// from `solution`; InputError at `key` otherwise, and where the derived
    /// field is undefined at every node (saying why). A derived field that is
    /// constant or non-physical adds a warning, naming the key.
    void provide_field(std::string_view key, const std::string& name, CurvilinearGrid& grid,
                       const FlowSolution* solution, std::vector<std::string>& warnings) const;

    Kind kind() const { return kind_; }
    /// The key that names the grid ("grid" or "source"), for messages.
    std::string_view grid_key() const { return kind_ == Kind::generated ? "source" : "grid"; }

private:
    TomlTable keys_;
    Kind kind_ = Kind::plot3d;
    std::optional<std::filesystem::path> grid_, solution_;
    std::optional<CurvilinearRequest> request_;
    Plot3dOverrides layout_;
    GasConstants gas_;
    std::int64_t block_ = -1;  // every block
};

}  // namespace hexray

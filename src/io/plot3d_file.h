#pragma once
// PLOT3D files as NASA's PLOT3D manual and VTK's vtkMultiBlockPLOT3DReader
// define them: 3D whole grids (XYZ), Q solutions and function files, binary
// (either byte order, with or without Fortran record markers, float32 or
// float64, with or without iblank, single- or multi-block) or ASCII.
//
// The layout is detected from the header and the file size: a layout is
// accepted only when it accounts for every byte of the file (trailing zero
// bytes allowed as padding). Exact fits win over padded ones; among equals
// the order is VTK's: its byte-order guess first, record markers before none,
// single block before multi-block, float32 before float64, no iblank before
// iblank. Overrides fix any of these choices.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/flow_solution.h"
#include "io/volume/value_codec.h"  // ByteOrder

namespace hexray {

enum class Plot3dPrecision { float32, float64 };

/// How a file was laid out. For ASCII files byte_order and record_markers
/// mean nothing and precision is float64 (numbers are parsed as doubles).
struct Plot3dFormat {
    ByteOrder byte_order = ByteOrder::Little;
    bool record_markers = false;
    Plot3dPrecision precision = Plot3dPrecision::float32;
    bool iblank = false;  // grid files only
    bool ascii = false;
    std::size_t blocks = 1;
    bool multi_block = false;  // the file starts with a block count
};

/// Choices the caller fixes instead of detection. byte_order, record_markers
/// and precision imply a binary file; iblank is ignored for Q and function files.
struct Plot3dOverrides {
    std::optional<ByteOrder> byte_order;
    std::optional<bool> record_markers;
    std::optional<Plot3dPrecision> precision;
    std::optional<bool> iblank;
    std::optional<bool> multi_block;
};

struct Plot3dGridFile {
    Plot3dFormat format;
    std::vector<CurvilinearGrid> blocks;
};

struct Plot3dSolutionFile {
    Plot3dFormat format;
    std::vector<FlowSolution> blocks;
};

struct Plot3dFunctionFile {
    Plot3dFormat format;
    std::vector<std::vector<std::vector<float>>> blocks;  // [block][variable][node]
};

/// Coordinates are kept as doubles; iblank, when present, goes to
/// CurvilinearGrid::set_iblank (only 0 blanks a node).
Plot3dGridFile read_plot3d_grid(const std::filesystem::path& path, const Plot3dOverrides& overrides = {});

/// `grid_dims`: the blocks' dims from the grid file; a mismatch is an
/// InputError naming both. An empty span checks nothing.
Plot3dSolutionFile read_plot3d_solution(const std::filesystem::path& path,
                                        std::span<const GridDims> grid_dims,
                                        const Plot3dOverrides& overrides = {});
Plot3dFunctionFile read_plot3d_function(const std::filesystem::path& path,
                                        std::span<const GridDims> grid_dims,
                                        const Plot3dOverrides& overrides = {});

}  // namespace hexray

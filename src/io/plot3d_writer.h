#pragma once
// Writing PLOT3D grid (XYZ) and solution (Q) files, 3D and "whole" (not by
// planes), the layouts NASA's PLOT3D manual describes and VTK's
// vtkMultiBlockPLOT3DReader reads:
//
//   grid:  [nblocks]  (ni nj nk) per block  then per block: x… y… z… [iblank…]
//   Q:     [nblocks]  (ni nj nk) per block  then per block: (Mach alpha Re time)
//                                                           ρ… ρu… ρv… ρw… e…
//
// Each bracketed or parenthesised group, and each block's arrays together,
// form one Fortran unformatted record: with record_markers, a 4-byte length
// in the file's byte order before and after it. Arrays run i fastest.
// Integers (counts, dims, iblank) are int32; reals are float32, or float64
// with `float64`. `nblocks` is written only with `multi_block`. The ASCII
// form writes the same values as text, each record starting on a new line;
// reals are written in the shortest form that reads back to the same float32
// (or float64) value.

#include <filesystem>
#include <span>

#include "grid/curvilinear_grid.h"
#include "grid/flow_solution.h"
#include "io/volume/value_codec.h"  // ByteOrder

namespace hexray {

struct Plot3dWriteOptions {
    ByteOrder byte_order = ByteOrder::Little;
    bool record_markers = true;
    bool float64 = false;
    bool iblank = false;       // grid files: the grid's iblank, or all 1 where it has none
    bool multi_block = false;  // write the block count first (required for more than one block)
    bool ascii = false;        // text; byte_order and record_markers do not apply
};

/// Writes the blocks' node positions through write_file_atomically. Throws
/// std::invalid_argument for no blocks, or several without multi_block;
/// InputError naming `path` when a dimension or a record is too large for
/// PLOT3D's 32-bit integers or the file cannot be written.
void write_plot3d_grid(const std::filesystem::path& path, std::span<const CurvilinearGrid> blocks,
                       const Plot3dWriteOptions& options);

/// Writes the blocks' Q variables and free-stream conditions likewise; also
/// std::invalid_argument when a block's arrays do not hold one value per node.
void write_plot3d_solution(const std::filesystem::path& path, std::span<const FlowSolution> blocks,
                           const Plot3dWriteOptions& options);

}  // namespace hexray

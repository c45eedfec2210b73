#pragma once
// What every PLOT3D reader shares about a file's shape: the kind of file, the
// per-block header, the records a block's data is stored in, and the words
// messages use for a layout.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grid/rectilinear_grid.h"  // GridDims
#include "io/plot3d_file.h"

namespace hexray::plot3d {

enum class FileKind { Grid, Solution, Function };

/// "grid", "Q" or "function", for messages.
std::string_view kind_name(FileKind kind);

/// One block as the header describes it.
struct BlockHeader {
    GridDims dims;
    std::uint64_t nodes = 0;
    std::uint64_t variables = 0;  // function files: arrays per block
};

/// One Fortran record: how many reals and int32s it holds, in that order.
struct RecordShape {
    std::uint64_t reals = 0;
    std::uint64_t ints = 0;
};

/// Integers per block in the dims record: ni nj nk, and nvars for function files.
std::size_t header_ints_per_block(FileKind kind);

/// The records of one block's data in file order (counts saturate, never wrap):
/// grid {3N reals [+ N iblank ints]}; Q {4 reals}, {5N reals}; function {nvars·N reals}.
std::vector<RecordShape> block_records(FileKind kind, const BlockHeader& block, bool iblank);

/// "40x32x32".
std::string dims_text(const GridDims& dims);
/// "big-endian, no record markers, single block, float32, no iblank", or
/// "ASCII, multi-block, iblank"; iblank is left out for Q and function files.
std::string describe_layout(const Plot3dFormat& format, FileKind kind);

}  // namespace hexray::plot3d

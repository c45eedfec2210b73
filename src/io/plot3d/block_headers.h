#pragma once
// The header every PLOT3D file starts with: [nblocks] and then the dims of
// each block (with nvars for function files), read the same way from binary
// and ASCII files.

#include <vector>

#include "io/plot3d/plot3d_layout.h"
#include "io/plot3d/value_reader.h"

namespace hexray::plot3d {

/// Reads the block count (when `multi_block`) and the dims record. Throws
/// InputError, before allocating anything the file cannot hold, for a block
/// count or dimension below 1 or a header longer than the file.
std::vector<BlockHeader> read_block_headers(ValueReader& in, FileKind kind, bool multi_block);

}  // namespace hexray::plot3d

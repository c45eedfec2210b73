#pragma once
// How far a ray may jump through empty space: for each block of a grid of
// blocks, its chessboard (L∞) distance, in blocks, to the nearest block that
// is not hidden, capped at 255 (0: the block itself shows). Every block less
// than that distance away is hidden too, so a ray in block b may cross the
// cube of blocks within radius − 1 of b in one jump (after Cohen and Sheffer
// 1994's proximity clouds), instead of one jump per block.

#include <array>
#include <cstdint>
#include <vector>

namespace hexray {

/// `hidden`: one flag per block, x fastest, `along` blocks per axis. Two
/// raster passes over the 26-neighbourhood's halves: exact for L∞.
std::vector<std::uint8_t> empty_block_radii(const std::vector<std::uint8_t>& hidden,
                                            const std::array<std::size_t, 3>& along);

}  // namespace hexray

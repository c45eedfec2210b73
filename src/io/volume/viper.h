#pragma once
// VIPER's rectilinear grid file as M §4.6–4.7 leave it (text, which M's file
// sizes imply: ~10 MB for 100³ nodes): the three node counts on one line;
// on the next a 1 for a mapped grid (0 for one that fills its box); for a
// mapped grid the flag value on the line after; then all x plane positions,
// all y, all z, and the data, one value per line, x fastest (M keeps the
// node order of the old format, which listed nodes x fastest). Nodes the
// mapping left empty hold the flag: twice the largest data value (M §4.6),
// so VIPER skips every cell with the flag at a corner.
//
// M's twice-the-largest is above every value only for a positive largest
// value; for a largest value m ≤ 0 the flag is m + 1, which still is.

#include <filesystem>
#include <optional>

#include "grid/rectilinear_grid.h"
#include "io/volume/volume_options.h"

namespace hexray {

/// One field (the first, or the one options.fields names); always written
/// as a mapped grid with its flag. InputError for several fields, a flag
/// beyond float's range, or encodings VIPER has not (it is text only).
void write_viper(const std::filesystem::path& path, const RectilinearGrid& grid, const VolumeWriteOptions& options);

/// The field is named "scalars" (VIPER names none); flagged nodes become
/// empty (NaN, validity 0).
RectilinearGrid read_viper(const std::filesystem::path& path);

/// The flag for data whose largest valid value is `largest` (nullopt: no
/// valid node, flag 1).
float viper_flag_value(std::optional<float> largest);

}  // namespace hexray

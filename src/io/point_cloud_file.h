#pragma once
// Scattered points with values, as `hexray splat` reads them:
//   .csv  a header line naming the columns, x, y and z among them (any
//         order, any case), then one point per line, numbers separated by
//         commas; blank lines and lines starting with '#' are skipped.
//   .ply  a PLY point cloud (ascii, binary_little_endian or
//         binary_big_endian): the `vertex` element's x, y, z and scalar
//         properties; other elements are skipped (those before `vertex`
//         must have no list properties).
// The value is the column or property named `field`. Points whose position
// or value is not finite are kept: the splat leaves them out.

#include <filesystem>
#include <string>
#include <vector>

#include "resample/splat_points.h"

namespace hexray {

/// True for the extensions read_point_cloud reads (.csv, .ply, any case).
bool is_point_cloud_file(const std::filesystem::path& path);

/// The points and their `field` values. Every problem (missing file, no x
/// column, no such field, a short line, a non-number) throws InputError
/// naming the file and line (and column) or byte, and what was expected.
SplatPoints read_point_cloud(const std::filesystem::path& path, const std::string& field);

SplatPoints read_csv_points(const std::filesystem::path& path, const std::string& field);
SplatPoints read_ply_points(const std::filesystem::path& path, const std::string& field);

}  // namespace hexray

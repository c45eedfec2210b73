#pragma once
// Finding a PLOT3D file's layout: every layout the overrides allow is tried
// against the header and the file size, and one is accepted only when it
// accounts for every byte (binary; trailing zero bytes may pad) or every
// number (ASCII). See plot3d_file.h for the order among several fits.

#include <filesystem>
#include <string_view>

#include "io/plot3d/plot3d_layout.h"

namespace hexray::plot3d {

/// The layout of `bytes` (the whole file), with `blocks` filled in. Throws
/// InputError naming the file, the offset where the most likely layout
/// failed and what each layout whose header made sense expected.
Plot3dFormat detect_layout(std::string_view bytes, const std::filesystem::path& file, FileKind kind,
                           const Plot3dOverrides& overrides);

}  // namespace hexray::plot3d

#pragma once
// Images through OpenImageIO (loaded only when needed: io/image_codec.h). The extension picks the format: .png (8-bit),
// .tif/.tiff (16-bit), .exr (32-bit float); all RGBA. Alpha is stored as
// given ("unassociated"): RGB already holds the background where the objects
// are transparent, so no reader may divide or multiply it by alpha.

#include <filesystem>

#include "core/image.h"

namespace hexray {

/// Writes `image` to `path` through a temporary file beside it, so a failure
/// leaves nothing behind. Throws InputError for an unknown extension or a
/// folder that cannot be written.
void write_image(const std::filesystem::path& path, const Image& image);

/// Reads an RGBA (or RGB, alpha then 1) image as floats, as stored.
Image read_image(const std::filesystem::path& path);

/// True when the extension of `path` names a format write_image knows.
bool is_supported_image_extension(const std::filesystem::path& path);

}  // namespace hexray

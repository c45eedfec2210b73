#pragma once
// Images through libpng (PNG) or OpenImageIO (the rest), each loaded only
// when needed (io/image_codec.h). The extension picks the format: .png
// (8-bit), .tif/.tiff (16-bit), .exr (32-bit float); all RGBA. An Image here
// is a frame: linear, premultiplied colour. EXR stores it as it is
// (premultiplied by definition, linear); PNG and TIFF, made for viewing,
// store unassociated alpha and sRGB-encoded colour, as ParaView writes them;
// each file's metadata says which (PNG's sRGB chunk, oiio:ColorSpace).

#include <filesystem>
#include <string>

#include "core/image.h"

namespace hexray {

/// Writes `image` to `path` through a temporary file beside it, so a failure
/// leaves nothing behind. Throws InputError for an unknown extension or a
/// folder that cannot be written.
void write_image(const std::filesystem::path& path, const Image& image);

/// Reads an RGBA (or RGB, alpha then 1) image back into a frame: linear,
/// premultiplied (sRGB files decoded, unassociated alpha multiplied in).
Image read_image(const std::filesystem::path& path);
/// The values as the file stores them (sRGB-encoded, unassociated for PNG
/// and TIFF), scaled to [0, 1] for integer formats.
Image read_stored_image(const std::filesystem::path& path);
/// The colour space the file's metadata names ("sRGB", "Linear": PNG's
/// sRGB or gAMA chunk, oiio:ColorSpace elsewhere), empty where it names none.
std::string image_color_space(const std::filesystem::path& path);

/// True when the extension of `path` names a format write_image knows.
bool is_supported_image_extension(const std::filesystem::path& path);

}  // namespace hexray

#pragma once
// PNG through libpng, for libhexray_png.so: 8-bit RGBA with unassociated
// alpha and sRGB-encoded colour (an sRGB chunk says so), as ParaView writes
// screenshots; read through the simplified API, written through the full one
// (the simplified one cannot choose zlib's level or the row filter).
// Functions return an error text, empty on success, so no exception leaves
// the module.

#include <string>

#include "core/image.h"

namespace hexray::png {

/// Writes the premultiplied linear frame: colour divided by alpha, encoded
/// by core/srgb.h, clamped, rounded to 8 bits (core/srgb_bytes.h).
std::string write(const std::string& file, const Image& frame);
/// Reads RGBA (grey or RGB files widened, alpha 1 where absent) as stored,
/// scaled to [0, 1], or (`decode`) as the frame write took.
std::string read(const std::string& file, Image& image, bool decode);
/// "sRGB" where the file has an sRGB chunk, "Linear" for a gAMA of 1.0,
/// else empty.
std::string color_space(const std::string& file, std::string& space);

}  // namespace hexray::png

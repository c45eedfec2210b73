#pragma once
// Text drawn into a frame with FreeType, for libhexray_png.so: the legend's
// and the bench plot's labels without OpenImageIO's ~260 libraries.

#include "core/image.h"
#include "io/image_codec.h"  // TextStyle

namespace hexray::freetype {

/// Draws UTF-8 `text` at (x, y), aligned by its ink box as `style` asks
/// (baseline: y is the baseline; left: x is the pen's start), composited
/// over the premultiplied frame with each glyph's coverage times the ink's
/// alpha. False when the font cannot be opened; characters the font lacks
/// are skipped.
bool draw_text(Image& image, int x, int y, const std::string& text, const TextStyle& style);

}  // namespace hexray::freetype

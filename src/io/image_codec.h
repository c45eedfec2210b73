#pragma once
// The doors to the image libraries, each a module of its own loaded with
// dlopen the first time it is needed (io/module_loader.h), so that
// `resample` or `info` load none and a render loads only what it writes:
// - libhexray_png.so (io/png_module/): PNG through libpng, and lettering
//   through FreeType — a handful of small libraries;
// - libhexray_oiio.so (io/oiio_module/): TIFF, EXR and reading any other
//   format through OpenImageIO, which binds some 260 shared libraries
//   (~0.3–1.5 s before its first call).

#include <string>

#include "core/image.h"

namespace hexray {

enum class ImageStorage { uint8, uint16, float32 };
enum class TextAlignX { left, right, center };
enum class TextAlignY { top, bottom, center, baseline };

struct TextStyle {
    std::string font;  // a TrueType file
    int size = 12;
    float color[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    TextAlignX align_x = TextAlignX::left;
    TextAlignY align_y = TextAlignY::baseline;
    int shadow = 0;  // radius of a dark halo, pixels
};

/// What the module offers. Errors come back as text (empty: success), so no
/// exception crosses the module's edge.
struct ImageCodec {
    static constexpr int kAbiVersion = 3;  // 3: two modules; draw_text only in libhexray_png.so
    int abi_version = kAbiVersion;
    /// Writes a premultiplied linear RGBA frame to `file` in the format the
    /// extension of `format_name` names: EXR as it is (premultiplied, linear),
    /// PNG and TIFF with unassociated alpha and sRGB-encoded colour; the
    /// file's metadata (oiio:ColorSpace) says which.
    std::string (*write)(const std::string& format_name, const std::string& file, const Image& image,
                         ImageStorage storage) = nullptr;
    /// Reads RGBA (RGB: alpha 1) floats: as stored, or (`decode`) as the
    /// premultiplied linear frame write takes.
    std::string (*read)(const std::string& file, Image& image, bool decode) = nullptr;
    /// The file's oiio:ColorSpace ("" where it has none) into `space`.
    std::string (*color_space)(const std::string& file, std::string& space) = nullptr;
    /// Draws `text` into the image's pixels; false when it cannot (no such
    /// font). Null in a module that letters nothing.
    bool (*draw_text)(Image& image, int x, int y, const std::string& text, const TextStyle& style) = nullptr;
};

/// The module for files with `path`'s extension: .png (any case) through
/// libhexray_png.so, every other through libhexray_oiio.so. Loaded on first
/// use; throws std::runtime_error naming the places tried when it cannot be.
const ImageCodec& image_codec_for(const std::string& path);
/// The module that letters images (FreeType, in libhexray_png.so).
const ImageCodec& text_codec();

}  // namespace hexray

/// Each module's one exported symbol.
extern "C" const void* hexray_image_codec();

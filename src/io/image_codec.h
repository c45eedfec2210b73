#pragma once
// The one door to OpenImageIO. OIIO pulls in some 260 shared libraries whose
// loading and relocation cost every hexray process ~0.3–0.6 s before main();
// so it lives in a module of its own (libhexray_oiio.so, built from
// io/oiio_module/) that is dlopen'ed the first time an image is written,
// read or lettered — by `render`, never by `resample` or `info`
// (io/module_loader.h).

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
    static constexpr int kAbiVersion = 2;  // 2: write takes premultiplied linear RGBA and encodes it per format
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
    /// Draws `text` into the image's pixels; false when it cannot (no such font).
    bool (*draw_text)(Image& image, int x, int y, const std::string& text, const TextStyle& style) = nullptr;
};

/// The module, loaded on first use (io/module_loader.h). Throws
/// std::runtime_error naming the places tried when it cannot be loaded.
const ImageCodec& image_codec();

}  // namespace hexray

/// The module's one exported symbol.
extern "C" const void* hexray_image_codec();

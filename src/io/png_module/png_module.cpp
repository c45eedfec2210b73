// libhexray_png.so: io/image_codec.h's ImageCodec for PNG files (libpng) and
// for lettering (FreeType). A handful of small libraries, against the ~260
// that OpenImageIO binds: a render that writes a PNG with a legend never
// loads libhexray_oiio.so.

#include "io/image_codec.h"
#include "io/png_module/freetype_text.h"
#include "io/png_module/png_file.h"

namespace hexray {
namespace {

std::string write(const std::string&, const std::string& file, const Image& image, ImageStorage storage) {
    if (storage != ImageStorage::uint8) return "libhexray_png.so writes 8-bit PNG only";
    return png::write(file, image);
}

const ImageCodec kCodec{ImageCodec::kAbiVersion, &write, &png::read, &png::color_space, &freetype::draw_text};

}  // namespace
}  // namespace hexray

extern "C" __attribute__((visibility("default"))) const void* hexray_image_codec() {
    return &hexray::kCodec;
}

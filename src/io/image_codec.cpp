#include "io/image_codec.h"

#include <stdexcept>
#include <string>

#include "core/file_extension.h"
#include "io/module_loader.h"

namespace hexray {
namespace {

const ImageCodec* load_codec(const char* module_file) {
    const auto* codec = static_cast<const ImageCodec*>(load_module_entry(module_file, "hexray_image_codec"));
    if (codec->abi_version != ImageCodec::kAbiVersion)
        throw std::runtime_error(std::string(module_file) + " is of another hexray version (rebuild hexray)");
    return codec;
}

const ImageCodec& png_codec() {
    static const ImageCodec* codec = load_codec("libhexray_png.so");  // a throw leaves it for the next call to retry
    return *codec;
}

const ImageCodec& oiio_codec() {
    static const ImageCodec* codec = load_codec("libhexray_oiio.so");
    return *codec;
}

bool names_png(const std::string& path) { return lower_extension(path) == ".png"; }

}  // namespace

const ImageCodec& image_codec_for(const std::string& path) { return names_png(path) ? png_codec() : oiio_codec(); }

const ImageCodec& text_codec() { return png_codec(); }

}  // namespace hexray

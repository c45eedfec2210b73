#include "io/image_codec.h"

#include <stdexcept>

#include "io/module_loader.h"

namespace hexray {
namespace {

const ImageCodec* load_codec() {
    const auto* codec = static_cast<const ImageCodec*>(load_module_entry("libhexray_oiio.so", "hexray_image_codec"));
    if (codec->abi_version != ImageCodec::kAbiVersion)
        throw std::runtime_error("libhexray_oiio.so is of another hexray version (rebuild hexray)");
    return codec;
}

}  // namespace

const ImageCodec& image_codec() {
    static const ImageCodec* codec = load_codec();  // a throw leaves it for the next call to retry
    return *codec;
}

}  // namespace hexray

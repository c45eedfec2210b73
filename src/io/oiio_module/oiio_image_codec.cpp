// libhexray_oiio.so: io/image_codec.h's ImageCodec through OpenImageIO, for
// TIFF and EXR (PNG and lettering are libhexray_png.so's). The only file
// that includes OpenImageIO; see image_codec.h for why it is a module of its
// own.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <vector>

#include "io/image_codec.h"

namespace hexray {
namespace {

OIIO::TypeDesc type_of(ImageStorage storage) {
    switch (storage) {
        case ImageStorage::uint8:
            return OIIO::TypeDesc::UINT8;
        case ImageStorage::uint16:
            return OIIO::TypeDesc::UINT16;
        case ImageStorage::float32:
            break;
    }
    return OIIO::TypeDesc::FLOAT;
}

// The frame is premultiplied linear RGBA. EXR keeps it so (premultiplied by
// definition, scene-linear); PNG and TIFF store unassociated alpha and, as
// 8- and 16-bit formats meant for viewing, sRGB-encoded colour: the colour is
// divided by alpha, then encoded, so a viewer compositing the file over its
// own background gets the frame's picture.
bool encode_for_storage(OIIO::ImageBuf& pixels, ImageStorage storage) {
    if (storage == ImageStorage::float32) return true;
    return OIIO::ImageBufAlgo::unpremult(pixels, pixels) &&
           OIIO::ImageBufAlgo::colorconvert(pixels, pixels, "linear", "sRGB", /*unpremult=*/false);
}

std::string write(const std::string& format_name, const std::string& file, const Image& image, ImageStorage storage) {
    // The plugin is chosen by the target's name; the bytes go to `file`.
    auto out = OIIO::ImageOutput::create(format_name);
    if (!out) return OIIO::geterror();
    const OIIO::TypeDesc type = type_of(storage);
    const OIIO::ImageSpec frame_spec(image.width(), image.height(), 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf pixels(frame_spec);
    pixels.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.data());
    if (!encode_for_storage(pixels, storage)) return pixels.geterror();
    OIIO::ImageSpec spec(image.width(), image.height(), 4, type);
    if (storage == ImageStorage::float32) {
        spec.attribute("oiio:ColorSpace", "Linear");
        spec.attribute("compression", "zip");
    } else {
        spec.attribute("oiio:UnassociatedAlpha", 1);
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    if (!out->open(file, spec)) return out->geterror();
    if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels.localpixels()) || !out->close()) return out->geterror();
    return {};
}

// Stored values, or (`decode`) the frame they came from: colour linear
// (files saying they are sRGB, or 8- and 16-bit files saying nothing, are
// decoded) and premultiplied (alpha is stored unassociated in PNG and TIFF).
std::string read(const std::string& file, Image& image, bool decode) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(file, &config);
    if (!in) return OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) return "image has fewer than 3 channels (expected RGB or RGBA)";
    OIIO::ImageBuf pixels(OIIO::ImageSpec(spec.width, spec.height, 4, OIIO::TypeDesc::FLOAT));
    std::vector<float> stored(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, stored.data())) return in->geterror();
    image = Image(spec.width, spec.height);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &stored[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
            image.at(x, y) = glm::vec4(p[0], p[1], p[2], spec.nchannels >= 4 ? p[3] : 1.0f);
        }
    if (!decode) return {};
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    const bool srgb = space == "sRGB" || (space.empty() && spec.format.basetype != OIIO::TypeDesc::FLOAT &&
                                          spec.format.basetype != OIIO::TypeDesc::HALF);
    const bool associated = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF;
    pixels.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.data());
    if (srgb && !OIIO::ImageBufAlgo::colorconvert(pixels, pixels, "sRGB", "linear", /*unpremult=*/false))
        return pixels.geterror();
    if (!associated && !OIIO::ImageBufAlgo::premult(pixels, pixels)) return pixels.geterror();
    pixels.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.data());
    return {};
}

std::string color_space(const std::string& file, std::string& space) {
    auto in = OIIO::ImageInput::open(file);
    if (!in) return OIIO::geterror();
    space = in->spec().get_string_attribute("oiio:ColorSpace");
    return {};
}

const ImageCodec kCodec{ImageCodec::kAbiVersion, &write, &read, &color_space, nullptr};

}  // namespace
}  // namespace hexray

extern "C" __attribute__((visibility("default"))) const void* hexray_image_codec() {
    return &hexray::kCodec;
}

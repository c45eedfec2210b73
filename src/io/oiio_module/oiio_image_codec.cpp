// libhexray_oiio.so: io/image_codec.h's ImageCodec through OpenImageIO. The
// only file that includes OpenImageIO; see image_codec.h for why it is a
// module of its own.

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

std::string write(const std::string& format_name, const std::string& file, const Image& image, ImageStorage storage) {
    // The plugin is chosen by the target's name; the bytes go to `file`.
    auto out = OIIO::ImageOutput::create(format_name);
    if (!out) return OIIO::geterror();
    const OIIO::TypeDesc type = type_of(storage);
    OIIO::ImageSpec spec(image.width(), image.height(), 4, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (type == OIIO::TypeDesc::FLOAT) spec.attribute("compression", "zip");
    if (!out->open(file, spec)) return out->geterror();
    if (!out->write_image(OIIO::TypeDesc::FLOAT, image.data()) || !out->close()) return out->geterror();
    return {};
}

std::string read(const std::string& file, Image& image) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(file, &config);
    if (!in) return OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) return "image has fewer than 3 channels (expected RGB or RGBA)";
    image = Image(spec.width, spec.height);
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) return in->geterror();
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &pixels[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
            image.at(x, y) = glm::vec4(p[0], p[1], p[2], spec.nchannels >= 4 ? p[3] : 1.0f);
        }
    return {};
}

OIIO::ImageBufAlgo::TextAlignX align(TextAlignX a) {
    using X = OIIO::ImageBufAlgo::TextAlignX;
    return a == TextAlignX::right ? X::Right : a == TextAlignX::center ? X::Center : X::Left;
}

OIIO::ImageBufAlgo::TextAlignY align(TextAlignY a) {
    using Y = OIIO::ImageBufAlgo::TextAlignY;
    return a == TextAlignY::top ? Y::Top : a == TextAlignY::bottom ? Y::Bottom : a == TextAlignY::center ? Y::Center : Y::Baseline;
}

bool draw_text(Image& image, int x, int y, const std::string& text, const TextStyle& style) {
    // Wraps the image's own pixels: the text lands in them directly.
    OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width(), image.height(), 4, OIIO::TypeDesc::FLOAT), image.data());
    if (OIIO::ImageBufAlgo::render_text(buffer, x, y, text, style.size, style.font, style.color, align(style.align_x),
                                        align(style.align_y), style.shadow))
        return true;
    (void)buffer.geterror();  // retrieved so OIIO does not report it again later
    return false;
}

const ImageCodec kCodec{ImageCodec::kAbiVersion, &write, &read, &draw_text};

}  // namespace
}  // namespace hexray

extern "C" __attribute__((visibility("default"))) const void* hexray_image_codec() {
    return &hexray::kCodec;
}

#include "io/image_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "io/atomic_file.h"

namespace hexray {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

OIIO::TypeDesc storage_type(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return OIIO::TypeDesc::UINT8;
    if (ext == ".tif" || ext == ".tiff") return OIIO::TypeDesc::UINT16;
    if (ext == ".exr") return OIIO::TypeDesc::FLOAT;
    throw InputError(SourceLocation{path}, "unsupported image format '" + path.extension().string() + "'",
                     ".png, .tif, .tiff or .exr");
}

}  // namespace

bool is_supported_image_extension(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".exr";
}

void write_image(const std::filesystem::path& path, const Image& image) {
    const OIIO::TypeDesc type = storage_type(path);
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        // The plugin is chosen by the target's name; the bytes go to `tmp`.
        auto out = OIIO::ImageOutput::create(path.string());
        if (!out) throw InputError(SourceLocation{path}, "cannot write image: " + OIIO::geterror());
        OIIO::ImageSpec spec(image.width(), image.height(), 4, type);
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (type == OIIO::TypeDesc::FLOAT) spec.attribute("compression", "zip");
        if (!out->open(tmp.string(), spec))
            throw InputError(SourceLocation{path}, "cannot write image: " + out->geterror());
        if (!out->write_image(OIIO::TypeDesc::FLOAT, image.data()) || !out->close())
            throw InputError(SourceLocation{path}, "cannot write image: " + out->geterror());
    });
}

Image read_image(const std::filesystem::path& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) throw InputError(SourceLocation{path}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) throw InputError(SourceLocation{path}, "image has fewer than 3 channels", "RGB or RGBA");
    Image image(spec.width, spec.height);
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw InputError(SourceLocation{path}, "cannot read image: " + in->geterror());
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &pixels[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
            image.at(x, y) = glm::vec4(p[0], p[1], p[2], spec.nchannels >= 4 ? p[3] : 1.0f);
        }
    return image;
}

}  // namespace hexray

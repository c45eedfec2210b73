#include "io/png_module/png_file.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/srgb.h"

namespace hexray::png {
namespace {

std::uint8_t quantize(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Straight (unassociated) sRGB bytes for one premultiplied linear pixel. A
// pixel without alpha keeps its colour as it is: premultiplied, it is black
// (or light a viewer cannot see).
void encode(const glm::vec4& p, std::uint8_t* out) {
    const double a = p.w;
    for (int c = 0; c < 3; ++c) {
        const double straight = a > 0.0 ? p[c] / a : p[c];
        out[c] = quantize(linear_to_srgb(std::clamp(straight, 0.0, 1.0)));
    }
    out[3] = quantize(a);
}

glm::vec4 decode(const std::uint8_t* in) {
    const float a = in[3] / 255.0f;
    glm::vec4 p(0.0f, 0.0f, 0.0f, a);
    for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(srgb_to_linear(in[c] / 255.0)) * a;
    return p;
}

png_image blank_image() {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    return image;
}

}  // namespace

std::string write(const std::string& file, const Image& frame) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(frame.width()) * frame.height() * 4);
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            encode(frame.at(x, y), &bytes[(static_cast<std::size_t>(y) * frame.width() + x) * 4]);
    png_image image = blank_image();
    image.width = static_cast<png_uint_32>(frame.width());
    image.height = static_cast<png_uint_32>(frame.height());
    image.format = PNG_FORMAT_RGBA;  // 8-bit, sRGB, not premultiplied: libpng writes the sRGB chunk
    if (png_image_write_to_file(&image, file.c_str(), /*convert_to_8bit=*/0, bytes.data(), /*row_stride=*/0,
                                nullptr))
        return {};
    return image.message[0] ? image.message : "libpng could not write the file";
}

std::string read(const std::string& file, Image& out, bool decode_frame) {
    png_image image = blank_image();
    if (!png_image_begin_read_from_file(&image, file.c_str())) return image.message;
    image.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> bytes(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, bytes.data(), 0, nullptr)) {
        png_image_free(&image);
        return image.message;
    }
    out = Image(static_cast<int>(image.width), static_cast<int>(image.height));
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) {
            const std::uint8_t* p = &bytes[(static_cast<std::size_t>(y) * out.width() + x) * 4];
            out.at(x, y) = decode_frame ? decode(p) : glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
        }
    return {};
}

// The chunks before the image data, read by hand: the simplified API does
// not say which colour chunk the file carries.
std::string color_space(const std::string& file, std::string& space) {
    std::ifstream in(file, std::ios::binary);
    unsigned char header[8];
    if (!in.read(reinterpret_cast<char*>(header), 8) || png_sig_cmp(header, 0, 8) != 0) return "not a PNG file";
    space.clear();
    for (unsigned char chunk[8]; in.read(reinterpret_cast<char*>(chunk), 8);) {
        const std::uint32_t length = png_get_uint_32(chunk);
        const std::string type(reinterpret_cast<const char*>(chunk + 4), 4);
        if (type == "sRGB") space = "sRGB";
        if (type == "gAMA" && space.empty() && length == 4) {
            unsigned char gamma[4];
            if (!in.read(reinterpret_cast<char*>(gamma), 4)) break;
            if (png_get_uint_32(gamma) == 100000) space = "Linear";
            in.seekg(4, std::ios::cur);  // the CRC
            continue;
        }
        if (type == "IDAT" || type == "IEND") break;
        in.seekg(static_cast<std::streamoff>(length) + 4, std::ios::cur);
    }
    return {};
}

}  // namespace hexray::png

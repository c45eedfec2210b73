#include "io/png_module/png_file.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/srgb.h"
#include "core/srgb_bytes.h"

namespace hexray::png {
namespace {

std::uint8_t quantize(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Straight (unassociated) sRGB bytes for one premultiplied linear pixel. A
// pixel without alpha keeps its colour as it is: premultiplied, it is black
// (or light a viewer cannot see).
void encode(const SrgbBytes& srgb, const glm::vec4& p, std::uint8_t* out) {
    const double a = p.w;
    for (int c = 0; c < 3; ++c) out[c] = srgb.encode(a > 0.0 ? p[c] / a : p[c]);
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

// libpng reports an error by longjmp from its error callback: the message is
// kept here, and the frame that called setjmp holds only plain data.
struct WriteError {
    char message[160] = "";
};

void keep_error(png_structp png, png_const_charp message) {
    auto* error = static_cast<WriteError*>(png_get_error_ptr(png));
    std::snprintf(error->message, sizeof error->message, "libpng: %s", message);
    png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

// The rows as 8-bit RGBA with the sRGB chunk (the simplified API's layout).
// Speed over size: zlib's fastest level and the Up filter alone write a
// 512² frame about 4× faster than libpng's defaults (level 6, every filter
// tried on every row) for files about 1.5× larger (bench/results/2026-12-17.md,
// "PNG writing").
bool write_rgba(std::FILE* out, png_uint_32 width, png_uint_32 height, const std::uint8_t* rgba, WriteError& error) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, keep_error, ignore_warning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, out);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_write_info(png, info);
    for (png_uint_32 y = 0; y < height; ++y) png_write_row(png, rgba + std::size_t{y} * width * 4);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::string write(const std::string& file, const Image& frame) {
    const SrgbBytes& srgb = SrgbBytes::table();
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(frame.width()) * frame.height() * 4);
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            encode(srgb, frame.at(x, y), &bytes[(static_cast<std::size_t>(y) * frame.width() + x) * 4]);
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (!out) return "cannot open the file for writing: " + std::string(std::strerror(errno));
    WriteError error;
    const bool written = write_rgba(out, static_cast<png_uint_32>(frame.width()),
                                    static_cast<png_uint_32>(frame.height()), bytes.data(), error);
    const bool closed = std::fclose(out) == 0;
    if (!written) return error.message[0] ? error.message : "libpng could not write the file";
    if (!closed) return "could not finish writing the file: " + std::string(std::strerror(errno));
    return {};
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

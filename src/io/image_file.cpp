#include "io/image_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "core/file_extension.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_codec.h"

namespace hexray {
namespace {

ImageStorage storage_type(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return ImageStorage::uint8;
    if (ext == ".tif" || ext == ".tiff") return ImageStorage::uint16;
    if (ext == ".exr") return ImageStorage::float32;
    throw InputError(SourceLocation{path}, "unsupported image format '" + path.extension().string() + "'",
                     ".png, .tif, .tiff or .exr");
}

}  // namespace

bool is_supported_image_extension(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".exr";
}

void write_image(const std::filesystem::path& path, const Image& image) {
    const ImageStorage storage = storage_type(path);
    const ImageCodec& codec = image_codec_for(path.string());
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        const std::string error = codec.write(path.string(), tmp.string(), image, storage);
        if (!error.empty()) throw InputError(SourceLocation{path}, "cannot write image: " + error);
    });
}

namespace {
Image read(const std::filesystem::path& path, bool decode) {
    Image image;
    const std::string error = image_codec_for(path.string()).read(path.string(), image, decode);
    if (!error.empty()) throw InputError(SourceLocation{path}, "cannot read image: " + error);
    return image;
}
}  // namespace

Image read_image(const std::filesystem::path& path) { return read(path, true); }

Image read_stored_image(const std::filesystem::path& path) { return read(path, false); }

std::string image_color_space(const std::filesystem::path& path) {
    std::string space;
    const std::string error = image_codec_for(path.string()).color_space(path.string(), space);
    if (!error.empty()) throw InputError(SourceLocation{path}, "cannot read image: " + error);
    return space;
}

}  // namespace hexray

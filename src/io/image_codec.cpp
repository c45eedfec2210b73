#include "io/image_codec.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace hexray {
namespace {

constexpr const char* kModuleName = "libhexray_oiio.so";

std::vector<std::filesystem::path> module_candidates() {
    std::vector<std::filesystem::path> paths;
    if (const char* env = std::getenv("HEXRAY_OIIO_MODULE"); env && *env) paths.emplace_back(env);
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) paths.push_back(exe.parent_path() / kModuleName);
#ifdef HEXRAY_OIIO_MODULE_DIR
    paths.push_back(std::filesystem::path(HEXRAY_OIIO_MODULE_DIR) / kModuleName);
#endif
    return paths;
}

const ImageCodec* load_codec() {
    std::string tried;
    for (const std::filesystem::path& path : module_candidates()) {
        // Never closed: the codec's functions are used until the process ends.
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            tried += "\n  " + path.string() + ": " + dlerror();
            continue;
        }
        using Entry = const ImageCodec* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(module, "hexray_image_codec"));
        const ImageCodec* codec = entry ? entry() : nullptr;
        if (codec && codec->abi_version == ImageCodec::kAbiVersion) return codec;
        tried += "\n  " + path.string() + ": not hexray's image module of this version";
    }
    throw std::runtime_error("cannot load the image module " + std::string(kModuleName) + " (OpenImageIO):" + tried);
}

}  // namespace

const ImageCodec& image_codec() {
    static const ImageCodec* codec = load_codec();  // a throw leaves it for the next call to retry
    return *codec;
}

}  // namespace hexray

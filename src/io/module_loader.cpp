#include "io/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexray {
namespace {

std::vector<std::filesystem::path> module_folders() {
    std::vector<std::filesystem::path> folders;
    if (const char* env = std::getenv("HEXRAY_MODULE_DIR"); env && *env) folders.emplace_back(env);
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) folders.push_back(exe.parent_path());
#ifdef HEXRAY_MODULE_BUILD_DIR
    folders.emplace_back(HEXRAY_MODULE_BUILD_DIR);
#endif
    return folders;
}

}  // namespace

const void* load_module_entry(const char* module_file, const char* entry) {
    std::string tried;
    for (const std::filesystem::path& folder : module_folders()) {
        const std::filesystem::path path = folder / module_file;
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            tried += "; " + std::string(dlerror());
            continue;
        }
        using Entry = const void* (*)();
        if (auto function = reinterpret_cast<Entry>(dlsym(module, entry))) return function();
        tried += "; " + path.string() + ": no " + entry;
    }
    throw std::runtime_error(std::string("cannot load hexray's module ") + module_file + " (tried" + tried + ")");
}

}  // namespace hexray

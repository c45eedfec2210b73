#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <system_error>

#include "core/error.h"

namespace hexray {

namespace {

// Process id plus a counter keeps concurrent writers (threads or processes)
// aiming at the same target from sharing a temporary file.
std::filesystem::path temporary_beside(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path tmp = path;
    tmp.replace_filename("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                         std::to_string(counter.fetch_add(1)));
    return tmp;
}

void remove_quietly(const std::filesystem::path& tmp) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           std::function<void(const std::filesystem::path& tmp)> write) {
    const std::filesystem::path folder =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        throw InputError(SourceLocation{path, {}, {}, {}},
                         "cannot write: folder '" + folder.string() + "' does not exist",
                         "an existing folder");
    }
    const std::filesystem::path tmp = temporary_beside(path);
    try {
        write(tmp);
    } catch (...) {
        remove_quietly(tmp);
        throw;
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        remove_quietly(tmp);
        throw InputError(SourceLocation{path, {}, {}, {}}, "cannot replace the file: " + ec.message());
    }
}

}  // namespace hexray

#include "io/atomic_file.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc 2.28)
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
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

// The folder must exist and take a new file: checked by creating the
// temporary file itself, so every writer reports an unwritable folder (a
// read-only mount, /proc, a path through a regular file) the same way, and
// before it has done any work.
void create_temporary(const std::filesystem::path& path, const std::filesystem::path& tmp) {
    const std::filesystem::path folder =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        const bool exists = std::filesystem::exists(folder, ec);
        throw InputError(SourceLocation(path),
                         "cannot write: '" + folder.string() + (exists ? "' is not a folder" : "' does not exist"),
                         "an existing folder");
    }
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        const std::string reason = std::strerror(errno);
        throw InputError(SourceLocation(path), "cannot create a file in '" + folder.string() + "': " + reason,
                         "a folder that can be written to");
    }
    ::close(fd);
}

}  // namespace

void check_output_folder(const std::filesystem::path& path) {
    const std::filesystem::path probe = temporary_beside(path);
    create_temporary(path, probe);
    remove_quietly(probe);
}

namespace {

// Where `path` is an existing regular file: swaps it with the finished
// `tmp` in one step (renameat2's RENAME_EXCHANGE), then removes the old
// file, now at `tmp`. A plain rename over an existing file makes ext4
// (auto_da_alloc) start writing the new file's data out before the rename
// returns: 11 ms for a resample's output on the machines hexray is measured
// on, whatever its size, as long as sampling 80×64×64. Either way the
// target exists throughout, old or new. False where nothing was swapped
// (no old file, not a regular file, no RENAME_EXCHANGE): then rename.
bool exchanged_with_old_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
#ifdef RENAME_EXCHANGE
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec))) return false;
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE) != 0) return false;
    remove_quietly(tmp);
    return true;
#else
    (void)tmp;
    (void)path;
    return false;
#endif
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           std::function<void(const std::filesystem::path& tmp)> write) {
    const std::filesystem::path tmp = temporary_beside(path);
    create_temporary(path, tmp);
    try {
        write(tmp);
    } catch (...) {
        remove_quietly(tmp);
        throw;
    }
    if (exchanged_with_old_file(tmp, path)) return;
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        remove_quietly(tmp);
        throw InputError(SourceLocation(path), "cannot replace the file: " + ec.message());
    }
}

}  // namespace hexray

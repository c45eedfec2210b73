#include "io/mapped_file.h"

#include "io/volume/text_header.h"

#if defined(__linux__)
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace hexray {

namespace {

#if defined(__linux__)
// The file mapped whole, its pages entered from the page cache in one call
// (MAP_POPULATE) instead of one fault each; nullptr where that fails.
void* map_whole_file(const std::filesystem::path& path, std::size_t size) {
    if (size == 0) return nullptr;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return nullptr;
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);  // the mapping keeps the file
    return map == MAP_FAILED ? nullptr : map;
}
#endif

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) {
    const auto size = static_cast<std::size_t>(file_size_of(path));  // its InputError for a missing file
#if defined(__linux__)
    map_ = map_whole_file(path, size);
    if (map_) {
        map_size_ = size;
        view_ = std::string_view(static_cast<const char*>(map_), size);
        return;
    }
#endif
    copy_ = read_file_bytes(path);
    view_ = copy_;
}

MappedFile::~MappedFile() {
#if defined(__linux__)
    if (map_) ::munmap(map_, map_size_);
#endif
}

}  // namespace hexray

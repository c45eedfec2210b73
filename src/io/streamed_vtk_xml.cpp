#include "io/streamed_vtk_xml.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace hexray {

StreamedVtkXmlFile::StreamedVtkXmlFile(const std::filesystem::path& file, const std::filesystem::path& target,
                                       VtkXmlRawLayout layout)
    : target_(target), layout_(std::move(layout)) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0)
        throw InputError(SourceLocation(target_), std::string("cannot open the file: ") + std::strerror(errno));
    for (const VtkXmlRawLayout::Text& t : layout_.texts) write_at(t.offset, std::as_bytes(std::span(t.bytes)));
}

StreamedVtkXmlFile::~StreamedVtkXmlFile() {
    if (fd_ >= 0) ::close(fd_);
}

void StreamedVtkXmlFile::write(std::size_t array, std::uint64_t offset, std::span<const std::byte> bytes) {
    const std::vector<std::uint64_t>& sizes = layout_.array_sizes;
    if (array >= sizes.size() || offset > sizes[array] || bytes.size() > sizes[array] - offset)
        throw std::out_of_range("StreamedVtkXmlFile::write: past the end of array " + std::to_string(array));
    write_at(layout_.array_offsets[array] + offset, bytes);
}

void StreamedVtkXmlFile::write_at(std::uint64_t offset, std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::pwrite(fd_, bytes.data(), bytes.size(), static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw InputError(SourceLocation(target_), std::string("writing the file failed: ") +
                                                          (n < 0 ? std::strerror(errno) : "no progress"));
        bytes = bytes.subspan(static_cast<std::size_t>(n));
        offset += static_cast<std::uint64_t>(n);
    }
}

void StreamedVtkXmlFile::close() {
    const int fd = fd_;
    fd_ = -1;
    if (fd >= 0 && ::close(fd) != 0)
        throw InputError(SourceLocation(target_), std::string("writing the file failed: ") + std::strerror(errno));
}

}  // namespace hexray

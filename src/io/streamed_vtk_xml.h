#pragma once
// A .vti or .vtr written while its point arrays are still being made: the
// XML and everything else first, each array's bytes as they come, at their
// own offsets, from any thread. A splat hands over its planes this way, so
// a large output is never held in memory whole: the pages of a 13 MB grid
// in memory cost as much again as the file's own (on the VMs hexray is
// measured on, a fresh 4 KiB page costs 20-40 us). The bytes are
// write_vtk_xml's for the same grid and arrays; parts of an array never
// written read as zeros (holes in a sparse file).

#include <cstdint>
#include <filesystem>
#include <span>

#include "io/volume/vtk_xml.h"

namespace hexray {

class StreamedVtkXmlFile {
public:
    /// Writes `layout`'s texts into `file` (a fresh, empty file: in
    /// practice write_file_atomically's temporary); `target` names the
    /// output in messages.
    StreamedVtkXmlFile(const std::filesystem::path& file, const std::filesystem::path& target, VtkXmlRawLayout layout);
    ~StreamedVtkXmlFile();
    StreamedVtkXmlFile(const StreamedVtkXmlFile&) = delete;
    StreamedVtkXmlFile& operator=(const StreamedVtkXmlFile&) = delete;

    /// Array `array`'s bytes from its byte `offset` on; thread-safe. Throws
    /// InputError (the disk full, say) or std::out_of_range past its end.
    void write(std::size_t array, std::uint64_t offset, std::span<const std::byte> bytes);
    /// Closes the file; throws InputError if that fails.
    void close();

private:
    void write_at(std::uint64_t offset, std::span<const std::byte> bytes);

    std::filesystem::path target_;
    VtkXmlRawLayout layout_;
    int fd_ = -1;
};

}  // namespace hexray

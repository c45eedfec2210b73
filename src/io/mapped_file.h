#pragma once
// A whole input file's bytes, mapped read-only from the page cache rather
// than copied into the heap. A copy touches a fresh page of memory for
// every 4 KiB of file, and on the VMs hexray is measured on each first
// touch costs 20-40 us: the blunt fin's two PLOT3D files (1.3 MB) took
// 5-15 ms to copy into 4 KiB pages, against 0.5 ms mapped (a heap in huge
// pages, app/huge_page_heap.h, copies about as fast; a mapping costs a
// page-table entry a 4 KiB page, which for a 16 MB file is more than the
// copy into huge pages, so large readers copy). Where mapping is not
// available (another system, an empty file, a pipe) the bytes are read as
// read_file_bytes reads them; the view is the same either way.

#include <filesystem>
#include <string>
#include <string_view>

namespace hexray {

class MappedFile {
public:
    /// Throws InputError as read_file_bytes does: "cannot read the file: ..."
    /// for a missing or unreadable file.
    explicit MappedFile(const std::filesystem::path& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    /// Every byte of the file; valid while this lives. (A file another
    /// process rewrites or truncates while it is being read is not guarded
    /// against, mapped or not.)
    std::string_view bytes() const { return view_; }
    /// Whether the bytes are mapped (false: read into memory).
    bool mapped() const { return map_ != nullptr; }

private:
    void* map_ = nullptr;
    std::size_t map_size_ = 0;
    std::string copy_;
    std::string_view view_;
};

}  // namespace hexray

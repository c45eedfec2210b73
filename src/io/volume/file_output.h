#pragma once
// Writing a volume file's bytes: a file is assembled from parts (header
// text, binary blocks) and written atomically, so a failure leaves no file.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string_view>
#include <vector>

namespace hexray {

/// Writes `parts` one after another to `path` (through a temporary file and
/// a rename); InputError naming `path` when the disk refuses.
void save_file(const std::filesystem::path& path, std::initializer_list<std::string_view> parts);
void save_file(const std::filesystem::path& path, const std::vector<std::string_view>& parts);

inline std::string_view as_chars(const std::vector<std::byte>& bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace hexray

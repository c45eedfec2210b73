#pragma once
// A file's extension as the readers and writers compare it: in lower case
// (".VTI" is ".vti"), with its dot; empty where the name has none.

#include <cctype>
#include <filesystem>
#include <string>

namespace hexray {

inline std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace hexray

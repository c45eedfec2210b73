#include "io/volume/file_output.h"

#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"

namespace hexray {

void save_file(const std::filesystem::path& path, const std::vector<std::string_view>& parts) {
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(SourceLocation{path, {}, {}, {}}, "cannot create the file");
        for (auto part : parts) out.write(part.data(), std::streamsize(part.size()));
        out.close();
        if (!out) throw InputError(SourceLocation{path, {}, {}, {}}, "writing the file failed");
    });
}

void save_file(const std::filesystem::path& path, std::initializer_list<std::string_view> parts) {
    save_file(path, std::vector<std::string_view>(parts));
}

}  // namespace hexray

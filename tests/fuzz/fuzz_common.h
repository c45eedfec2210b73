#pragma once
// What every harness shares: a private folder for the files the readers
// need, and the rule that InputError is the only exception bad input may
// raise. Anything else escaping a reader (another exception, a crash, a leak,
// a huge allocation, a hang) is a bug that libFuzzer reports.

#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "core/error.h"

namespace hexray::fuzz {

/// A folder of this process's own, on tmpfs (/dev/shm) where there is one,
/// removed when the process exits normally.
class WorkDir {
public:
    WorkDir() {
        std::error_code ec;
        const char* base = std::filesystem::is_directory("/dev/shm", ec) && access("/dev/shm", W_OK) == 0
                               ? "/dev/shm"
                               : (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
        std::string pattern = std::string(base) + "/hexray-fuzz-XXXXXX";
        if (!mkdtemp(pattern.data())) std::abort();
        path_ = pattern;
    }
    ~WorkDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    WorkDir(const WorkDir&) = delete;
    WorkDir& operator=(const WorkDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline const std::filesystem::path& work_dir() {
    static const WorkDir dir;
    return dir.path();
}

/// Writes `bytes` to work_dir()/name, replacing what was there.
inline std::filesystem::path write_file(std::string_view name, std::string_view bytes) {
    const std::filesystem::path path = work_dir() / std::string(name);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) std::abort();
    return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read`, which may fail only with InputError. With HEXRAY_FUZZ_VERBOSE
/// set, says on stderr how each read ended (for checking the seeds).
template <class F>
void expect_input_error_only(F&& read) {
    static const bool verbose = std::getenv("HEXRAY_FUZZ_VERBOSE") != nullptr;
    try {
        read();
        if (verbose) std::fprintf(stderr, "read: ok\n");
    } catch (const InputError& e) {
        // The expected outcome for bad input.
        if (verbose) std::fprintf(stderr, "read: InputError: %s\n", e.what());
    }
}

}  // namespace hexray::fuzz

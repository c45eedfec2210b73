#pragma once
// Errors a user can cause (a bad file, a bad scene key, absurd sizes) are
// `hexray::InputError`s; the command prints `what()` and exits 2. Their
// message always starts with where the problem is: "FILE:LINE:COL: ",
// "FILE: byte OFFSET: " for binary files, or "FILE: " when no finer place
// applies. Anything else that escapes is an internal error (exit 3).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace hexray {

/// Where in an input a problem lies. Fill what is known; the rest stays empty.
struct SourceLocation {
    SourceLocation() = default;
    explicit SourceLocation(std::filesystem::path f) : file(std::move(f)) {}
    SourceLocation(std::filesystem::path f, std::optional<std::uint32_t> line_number,
                   std::optional<std::uint32_t> column_number = {},
                   std::optional<std::uint64_t> offset = {})
        : file(std::move(f)), line(line_number), column(column_number), byte_offset(offset) {}
    static SourceLocation at_byte(std::filesystem::path f, std::uint64_t offset) {
        return SourceLocation(std::move(f), {}, {}, offset);
    }

    std::filesystem::path file;
    std::optional<std::uint32_t> line;     // 1-based, text files
    std::optional<std::uint32_t> column;   // 1-based, text files
    std::optional<std::uint64_t> byte_offset;  // binary files

    /// "FILE:LINE:COL", "FILE:LINE", "FILE: byte N" or "FILE".
    std::string to_string() const;
};

class InputError : public std::runtime_error {
public:
    /// `what` says what was wrong; `expected` (optional) what was expected instead.
    InputError(const SourceLocation& where, const std::string& what,
               const std::string& expected = {});
    /// For problems that have no file (a bad command-line value, say).
    explicit InputError(const std::string& message);

    const SourceLocation& location() const { return where_; }

private:
    SourceLocation where_;
};

}  // namespace hexray

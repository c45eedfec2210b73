#pragma once
// Reading the text headers of volume files (legacy VTK, NRRD, MetaImage):
// the whole file in memory, a cursor that knows its line for messages, and
// number parsing that reports where a bad number was.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace hexray {

/// The whole file; throws InputError when it cannot be opened or read.
std::string read_file_bytes(const std::filesystem::path& path);
std::uintmax_t file_size_of(const std::filesystem::path& path);

SourceLocation at_line(const std::filesystem::path& file, std::size_t line);
SourceLocation at_byte(const std::filesystem::path& file, std::uint64_t offset);
SourceLocation in_file(const std::filesystem::path& file);

/// Walks a text header line by line or token by token; binary data may
/// follow the header, so it never looks past what it is asked for.
class TextCursor {
public:
    TextCursor(std::string_view text, std::filesystem::path file) : text_(text), file_(std::move(file)) {}

    bool at_end() const { return pos_ >= text_.size(); }
    /// The next line without its "\n" or "\r\n"; nullopt at the end.
    std::optional<std::string_view> next_line();
    /// The next whitespace-separated token (crossing lines); empty at the end.
    std::string_view next_token();
    /// Skips the rest of the current line, its line break included.
    void skip_rest_of_line();
    /// What is left of the current line (no line break), moving past its end.
    std::string_view rest_of_line();
    /// Skips spaces and line breaks.
    void skip_whitespace();

    std::size_t offset() const { return pos_; }
    void advance(std::size_t bytes);
    std::string_view rest() const { return text_.substr(std::min(pos_, text_.size())); }
    std::string_view text() const { return text_; }
    /// Line of the last line or token returned (1-based).
    std::size_t line() const { return last_line_; }
    SourceLocation here() const { return at_line(file_, last_line_); }
    SourceLocation here_byte() const { return at_byte(file_, pos_); }
    const std::filesystem::path& file() const { return file_; }

private:
    void step_over(char c);

    std::string_view text_;
    std::filesystem::path file_;
    std::size_t pos_ = 0;
    std::size_t current_line_ = 1;
    std::size_t last_line_ = 1;
};

std::string_view trim(std::string_view s);
std::vector<std::string_view> split_words(std::string_view s);
std::string to_lower(std::string_view s);

/// Parse a whole token as a number or throw InputError at `where` naming `what`.
std::int64_t parse_integer(std::string_view token, const SourceLocation& where, std::string_view what);
double parse_real(std::string_view token, const SourceLocation& where, std::string_view what);
std::vector<double> parse_reals(const std::vector<std::string_view>& tokens, const SourceLocation& where,
                                std::string_view what);

/// Three node counts read from a header: each must be a whole number >= 1 and
/// their product must stay below 2^60, so that times 8 bytes it fits in 64 bits.
struct NodeCounts {
    std::size_t n[3];
    std::uint64_t node_count;
};
/// The same checks for counts already parsed.
NodeCounts check_node_counts(const std::int64_t (&n)[3], const SourceLocation& where, std::string_view what);
NodeCounts parse_node_counts(const std::vector<std::string_view>& tokens, const SourceLocation& where,
                             std::string_view what);

/// Shortest text that reads back as the same double ("0.1", "1e+300", "nan").
std::string format_real(double value);
/// Values as text, `per_line` to a line; integer types print as integers.
std::string format_values(const std::vector<float>& values, bool as_integers, std::size_t per_line);

/// Throws InputError at `where` unless `available` bytes hold `needed`.
void require_bytes(std::uint64_t needed, std::uint64_t available, const SourceLocation& where,
                   std::string_view what);

}  // namespace hexray

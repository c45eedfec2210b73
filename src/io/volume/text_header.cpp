#include "io/volume/text_header.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <limits>
#include <system_error>

namespace hexray {

namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string quoted(std::string_view token) { return "'" + std::string(token) + "'"; }

}  // namespace

std::uintmax_t file_size_of(const std::filesystem::path& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(in_file(path), "cannot read the file: " + ec.message(), "an existing, readable file");
    return size;
}

std::string read_file_bytes(const std::filesystem::path& path) {
    const auto size = file_size_of(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(in_file(path), "cannot open the file");
    std::string bytes(size, '\0');
    in.read(bytes.data(), std::streamsize(size));
    if (std::size_t(in.gcount()) != size) throw InputError(in_file(path), "cannot read the file");
    return bytes;
}

SourceLocation at_line(const std::filesystem::path& file, std::size_t line) {
    return SourceLocation{file, std::uint32_t(line), {}, {}};
}

SourceLocation at_byte(const std::filesystem::path& file, std::uint64_t offset) {
    return SourceLocation{file, {}, {}, offset};
}

SourceLocation in_file(const std::filesystem::path& file) { return SourceLocation{file, {}, {}, {}}; }

void TextCursor::step_over(char c) {
    if (c == '\n') ++current_line_;
    ++pos_;
}

std::optional<std::string_view> TextCursor::next_line() {
    if (at_end()) return std::nullopt;
    last_line_ = current_line_;
    const std::size_t start = pos_;
    std::size_t end = text_.find('\n', start);
    if (end == std::string_view::npos) end = text_.size();
    pos_ = std::min(end + 1, text_.size());
    if (end < text_.size()) ++current_line_;
    std::string_view line = text_.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

void TextCursor::skip_whitespace() {
    while (!at_end() && is_space(text_[pos_])) step_over(text_[pos_]);
}

std::string_view TextCursor::next_token() {
    skip_whitespace();
    last_line_ = current_line_;
    const std::size_t start = pos_;
    while (!at_end() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
}

void TextCursor::skip_rest_of_line() {
    while (!at_end() && text_[pos_] != '\n') ++pos_;
    if (!at_end()) step_over('\n');
}

std::string_view TextCursor::rest_of_line() {
    last_line_ = current_line_;
    const std::size_t start = pos_;
    skip_rest_of_line();
    std::string_view line = text_.substr(start, pos_ - start);
    if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

void TextCursor::advance(std::size_t bytes) {
    // Binary data may hold '\n' bytes; counting them keeps later line numbers
    // the ones a pager or `sed -n` shows.
    const std::size_t end = std::min(text_.size(), pos_ + bytes);
    current_line_ += std::size_t(
        std::count(text_.begin() + std::ptrdiff_t(pos_), text_.begin() + std::ptrdiff_t(end), '\n'));
    pos_ = end;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && is_space(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !is_space(s[i])) ++i;
        if (i > start) words.push_back(s.substr(start, i - start));
    }
    return words;
}

std::string to_lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

std::int64_t parse_integer(std::string_view token, const SourceLocation& where, std::string_view what) {
    std::int64_t value = 0;
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || token.empty()) {
        throw InputError(where, std::string(what) + " " + quoted(token) + " is not a whole number",
                         "an integer");
    }
    return value;
}

double parse_real(std::string_view token, const SourceLocation& where, std::string_view what) {
    double value = 0.0;
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    // Out-of-range numbers (denormals, 1e999) are reported as errc::result_out_of_range:
    // those are numbers, not garbage, so only a token that is not wholly a number fails.
    if ((ec != std::errc() && ec != std::errc::result_out_of_range) || end != token.data() + token.size() ||
        token.empty()) {
        throw InputError(where, std::string(what) + " " + quoted(token) + " is not a number",
                         "a decimal number");
    }
    return value;
}

std::vector<double> parse_reals(const std::vector<std::string_view>& tokens, const SourceLocation& where,
                                std::string_view what) {
    std::vector<double> values;
    values.reserve(tokens.size());
    for (auto token : tokens) values.push_back(parse_real(token, where, what));
    return values;
}

NodeCounts check_node_counts(const std::int64_t (&n)[3], const SourceLocation& where, std::string_view what) {
    NodeCounts counts{};
    counts.node_count = 1;
    for (int axis = 0; axis < 3; ++axis) {
        if (n[axis] < 1) {
            throw InputError(where,
                             std::string(what) + " " + std::to_string(n[axis]) + " is not a node count",
                             "a whole number >= 1");
        }
        if (std::uint64_t(n[axis]) > (std::uint64_t(1) << 60) / counts.node_count) {
            throw InputError(where, std::string(what) + " multiply to an absurd node count",
                             "dimensions whose product fits in memory");
        }
        counts.n[axis] = std::size_t(n[axis]);
        counts.node_count *= std::uint64_t(n[axis]);
    }
    return counts;
}

NodeCounts parse_node_counts(const std::vector<std::string_view>& tokens, const SourceLocation& where,
                             std::string_view what) {
    if (tokens.size() != 3) {
        throw InputError(where, std::string(what) + " has " + std::to_string(tokens.size()) + " numbers",
                         "3 node counts");
    }
    std::int64_t n[3];
    for (int axis = 0; axis < 3; ++axis) n[axis] = parse_integer(tokens[axis], where, what);
    return check_node_counts(n, where, what);
}

std::string format_real(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string format_values(const std::vector<float>& values, bool as_integers, std::size_t per_line) {
    std::string out;
    out.reserve(values.size() * 8);
    char buffer[64];
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto result = as_integers
                                ? std::to_chars(buffer, buffer + sizeof buffer, std::int64_t(values[i]))
                                : std::to_chars(buffer, buffer + sizeof buffer, values[i]);
        out.append(buffer, result.ptr);
        out += (i + 1) % per_line == 0 || i + 1 == values.size() ? '\n' : ' ';
    }
    return out;
}

void require_bytes(std::uint64_t needed, std::uint64_t available, const SourceLocation& where,
                   std::string_view what) {
    if (needed > available) {
        throw InputError(where,
                         std::string(what) + " needs " + std::to_string(needed) + " bytes but only " +
                             std::to_string(available) + " remain",
                         "a file as long as its header promises");
    }
}

}  // namespace hexray

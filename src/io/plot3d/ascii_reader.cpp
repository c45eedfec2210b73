#include "io/plot3d/ascii_reader.h"

#include <algorithm>
#include <limits>
#include <string>

#include "io/plot3d/saturating.h"

namespace hexray::plot3d {

namespace {

// Numbers as Fortran writes them, NaN and Infinity included: a grid whose
// first coordinate is NaN is still a text file.
bool is_text_byte(char c) {
    static constexpr std::string_view kAllowed = "0123456789.+-eEdD \t\r\nnNaAiIfFtTyY";
    return kAllowed.find(c) != std::string_view::npos;
}

}  // namespace

bool looks_like_text(std::string_view bytes) {
    const std::string_view start = bytes.substr(0, 12);
    return !start.empty() && std::all_of(start.begin(), start.end(), is_text_byte);
}

AsciiReader::AsciiReader(std::string_view text, std::filesystem::path file) : cursor_(text, std::move(file)) {
    // Counted up front so that a header's sizes can be checked against what
    // the file holds before anything is allocated.
    TextCursor counter = cursor_;
    while (!counter.next_token().empty()) {
        ++total_;
        last_line_ = counter.line();
    }
}

bool AsciiReader::can_hold(const RecordShape& shape) const {
    return saturating_add(shape.reals, shape.ints) <= total_ - read_;
}

void AsciiReader::require(std::uint64_t count, std::string_view what) {
    if (count > total_ - read_) {
        throw InputError(at_line(cursor_.file(), last_line_),
                         "the file ends after " + std::to_string(total_) + " numbers, but " +
                             std::to_string(count) + " " + std::string(what) + " follow number " +
                             std::to_string(read_),
                         "as many numbers as the header says");
    }
}

std::string_view AsciiReader::next(std::string_view what) {
    const std::string_view token = cursor_.next_token();
    if (token.empty()) throw InputError(cursor_.here(), "the file ends early", std::string(what));
    ++read_;
    return token;
}

double AsciiReader::next_real() {
    std::string token(next("a real number"));
    std::replace_if(
        token.begin(), token.end(), [](char c) { return c == 'd' || c == 'D'; }, 'e');
    return parse_real(token, cursor_.here(), "number");
}

std::vector<double> AsciiReader::read_reals(std::uint64_t count) {
    require(count, "reals");
    std::vector<double> values(static_cast<std::size_t>(count));
    for (double& value : values) value = next_real();
    return values;
}

std::vector<float> AsciiReader::read_floats(std::uint64_t count) {
    require(count, "reals");
    std::vector<float> values(static_cast<std::size_t>(count));
    for (float& value : values) value = static_cast<float>(next_real());
    return values;
}

std::vector<std::int32_t> AsciiReader::read_ints(std::uint64_t count) {
    require(count, "integers");
    std::vector<std::int32_t> values(static_cast<std::size_t>(count));
    for (std::int32_t& value : values) {
        const std::int64_t wide = parse_integer(next("an integer"), cursor_.here(), "integer");
        if (wide < std::numeric_limits<std::int32_t>::min() ||
            wide > std::numeric_limits<std::int32_t>::max()) {
            throw InputError(cursor_.here(), "integer " + std::to_string(wide) + " is out of range",
                             "a 32-bit integer");
        }
        value = std::int32_t(wide);
    }
    return values;
}

}  // namespace hexray::plot3d

#pragma once
// An ASCII PLOT3D file: the same records as the binary form written as
// whitespace-separated numbers, so records are only a way of counting.
// Reals may use Fortran's D exponent (1.5D+02).

#include <filesystem>
#include <string_view>

#include "io/plot3d/value_reader.h"
#include "io/volume/text_header.h"

namespace hexray::plot3d {

/// Whether the file starts like text (as VTK's reader decides: the first 12
/// bytes are all digits, signs, points, exponent letters or white space).
bool looks_like_text(std::string_view bytes);

class AsciiReader final : public ValueReader {
public:
    AsciiReader(std::string_view text, std::filesystem::path file);

    void open_record(const RecordShape&) override {}
    void close_record() override {}
    std::vector<double> read_reals(std::uint64_t count) override;
    std::vector<float> read_floats(std::uint64_t count) override;
    std::vector<std::int32_t> read_ints(std::uint64_t count) override;
    bool can_hold(const RecordShape& shape) const override;
    SourceLocation here() const override { return cursor_.here(); }

    std::uint64_t numbers_in_file() const { return total_; }
    std::uint64_t numbers_read() const { return read_; }
    /// The line the last number of the file is on.
    std::size_t last_line() const { return last_line_; }

private:
    void require(std::uint64_t count, std::string_view what);
    std::string_view next(std::string_view what);
    double next_real();

    TextCursor cursor_;
    std::uint64_t total_ = 0;
    std::uint64_t read_ = 0;
    std::size_t last_line_ = 1;
};

}  // namespace hexray::plot3d

#pragma once
// The records of a binary PLOT3D file held in memory: values in the file's
// byte order and precision, and, when the file has them, the Fortran record
// markers (a 4-byte length before and after each record) checked as it goes.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

#include "io/plot3d/value_reader.h"

namespace hexray::plot3d {

/// A record marker that does not match its record: the sign, during layout
/// detection, that a layout with markers is the wrong guess.
class RecordMarkerError : public InputError {
public:
    using InputError::InputError;
};

class BinaryReader final : public ValueReader {
public:
    /// `format` gives byte order, precision and whether records have markers.
    BinaryReader(std::string_view bytes, const Plot3dFormat& format, std::filesystem::path file);

    void open_record(const RecordShape& shape) override;
    void close_record() override;
    std::vector<double> read_reals(std::uint64_t count) override;
    std::vector<float> read_floats(std::uint64_t count) override;
    std::vector<std::int32_t> read_ints(std::uint64_t count) override;
    bool can_hold(const RecordShape& shape) const override;
    SourceLocation here() const override { return SourceLocation::at_byte(file_, position_); }

    /// Passes over a whole record without decoding it (layout detection).
    void skip_record(const RecordShape& shape);
    /// Bytes a record of `shape` takes, markers included; saturates.
    std::uint64_t stored_size(const RecordShape& shape) const;
    std::uint64_t position() const { return position_; }

private:
    std::uint64_t payload_size(const RecordShape& shape) const;
    std::span<const std::byte> take(std::uint64_t size, std::string_view what);
    std::uint64_t read_marker(std::string_view which);

    std::string_view bytes_;
    Plot3dFormat format_;
    std::filesystem::path file_;
    std::uint64_t position_ = 0;
    std::uint64_t open_payload_ = 0;  // size of the record being read
};

}  // namespace hexray::plot3d

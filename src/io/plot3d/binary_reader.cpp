#include "io/plot3d/binary_reader.h"

#include <limits>
#include <string>

#include "io/plot3d/saturating.h"
#include "io/volume/value_codec.h"

namespace hexray::plot3d {

namespace {

constexpr std::uint64_t kMarkerSize = 4;
constexpr std::uint64_t kIntSize = 4;

ValueType real_type(const Plot3dFormat& format) {
    return format.precision == Plot3dPrecision::float64 ? ValueType::Float64 : ValueType::Float32;
}

}  // namespace

BinaryReader::BinaryReader(std::string_view bytes, const Plot3dFormat& format, std::filesystem::path file)
    : bytes_(bytes), format_(format), file_(std::move(file)) {}

std::uint64_t BinaryReader::payload_size(const RecordShape& shape) const {
    return saturating_add(saturating_multiply(shape.reals, value_size(real_type(format_))),
                          saturating_multiply(shape.ints, kIntSize));
}

std::uint64_t BinaryReader::stored_size(const RecordShape& shape) const {
    return saturating_add(payload_size(shape), format_.record_markers ? 2 * kMarkerSize : 0);
}

bool BinaryReader::can_hold(const RecordShape& shape) const {
    return stored_size(shape) <= bytes_.size() - position_;
}

std::span<const std::byte> BinaryReader::take(std::uint64_t size, std::string_view what) {
    const std::uint64_t remaining = bytes_.size() - position_;
    if (size > remaining) {
        throw InputError(here(),
                         std::string(what) + " needs " + std::to_string(size) + " bytes but only " +
                             std::to_string(remaining) + " remain",
                         "a file as long as its header says");
    }
    const auto* start = reinterpret_cast<const std::byte*>(bytes_.data()) + position_;
    position_ += size;
    return {start, std::size_t(size)};
}

std::uint64_t BinaryReader::read_marker(std::string_view which) {
    const auto bytes = take(kMarkerSize, std::string(which) + " record marker");
    const std::int32_t value = std::int32_t(decode_as_double(bytes, ValueType::Int32, format_.byte_order)[0]);
    return value < 0 ? std::numeric_limits<std::uint64_t>::max() : std::uint64_t(value);
}

void BinaryReader::open_record(const RecordShape& shape) {
    open_payload_ = payload_size(shape);
    if (!format_.record_markers) return;
    const SourceLocation where = here();
    if (open_payload_ > std::uint64_t(std::numeric_limits<std::int32_t>::max())) {
        throw InputError(where, "a record of " + std::to_string(open_payload_) + " bytes",
                         "records short enough for a 4-byte record marker");
    }
    const std::uint64_t marker = read_marker("leading");
    if (marker != open_payload_) {
        throw RecordMarkerError(where, "record marker " + std::to_string(std::int64_t(marker)),
                                std::to_string(open_payload_) + ", the record's length");
    }
}

void BinaryReader::close_record() {
    if (!format_.record_markers) return;
    const SourceLocation where = here();
    const std::uint64_t marker = read_marker("trailing");
    if (marker != open_payload_) {
        throw RecordMarkerError(where, "trailing record marker " + std::to_string(std::int64_t(marker)),
                                std::to_string(open_payload_) + ", as the leading marker");
    }
}

void BinaryReader::skip_record(const RecordShape& shape) {
    open_record(shape);
    take(open_payload_, "a record of " + std::to_string(shape.reals) + " reals and " +
                            std::to_string(shape.ints) + " integers");
    close_record();
}

std::vector<double> BinaryReader::read_reals(std::uint64_t count) {
    const ValueType type = real_type(format_);
    const auto bytes = take(saturating_multiply(count, value_size(type)), std::to_string(count) + " reals");
    return decode_as_double(bytes, type, format_.byte_order);
}

std::vector<float> BinaryReader::read_floats(std::uint64_t count) {
    const ValueType type = real_type(format_);
    const auto bytes = take(saturating_multiply(count, value_size(type)), std::to_string(count) + " reals");
    return decode_as_float(bytes, type, format_.byte_order);
}

std::vector<std::int32_t> BinaryReader::read_ints(std::uint64_t count) {
    const auto bytes = take(saturating_multiply(count, kIntSize), std::to_string(count) + " integers");
    const std::vector<double> wide = decode_as_double(bytes, ValueType::Int32, format_.byte_order);
    // Every int32 is exact as a double.
    return std::vector<std::int32_t>(wide.begin(), wide.end());
}

}  // namespace hexray::plot3d

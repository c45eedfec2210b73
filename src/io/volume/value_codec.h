#pragma once
// Typed values on disk <-> floats in memory: the element types the volume
// formats share, their byte order, and the one place that swaps bytes.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"

namespace hexray {

enum class ValueType { UInt8, Int8, UInt16, Int16, Int32, UInt32, Float32, Float64 };
enum class ByteOrder { Little, Big };

ByteOrder native_byte_order();
std::size_t value_size(ValueType type);
bool is_integer(ValueType type);
/// Short stable names for messages: "u8", "i8", "u16", "i16", "i32", "u32", "f32", "f64".
std::string value_type_name(ValueType type);

/// Decodes bytes.size() / value_size(type) values; bytes.size() must be a
/// multiple of value_size(type) (std::invalid_argument otherwise).
std::vector<float> decode_as_float(std::span<const std::byte> bytes, ValueType type, ByteOrder order);
/// Same, keeping doubles exact: for plane coordinates.
std::vector<double> decode_as_double(std::span<const std::byte> bytes, ValueType type, ByteOrder order);
/// One unsigned integer of 4 or 8 bytes (VTK XML block headers).
std::uint64_t decode_unsigned(std::span<const std::byte> bytes, ByteOrder order);

/// Encodes values; NaN is kept for float types. For integer types a value
/// that is not a whole number in the type's range throws InputError at
/// `target`, naming the node and the range, since rounding or clamping would
/// silently change the data.
std::vector<std::byte> encode_values(std::span<const float> values, ValueType type, ByteOrder order,
                                     const SourceLocation& target);
std::vector<std::byte> encode_doubles(std::span<const double> values, ValueType type, ByteOrder order,
                                      const SourceLocation& target);
/// An unsigned integer of `size` (4 or 8) bytes.
void append_unsigned(std::vector<std::byte>& out, std::uint64_t value, std::size_t size, ByteOrder order);

}  // namespace hexray

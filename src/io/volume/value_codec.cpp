#include "io/volume/value_codec.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hexray {

namespace {

// Calls `f` with a value of the C++ type stored as `type`.
template <typename F>
decltype(auto) with_cpp_type(ValueType type, F&& f) {
    switch (type) {
        case ValueType::UInt8:
            return f(std::uint8_t{});
        case ValueType::Int8:
            return f(std::int8_t{});
        case ValueType::UInt16:
            return f(std::uint16_t{});
        case ValueType::Int16:
            return f(std::int16_t{});
        case ValueType::Int32:
            return f(std::int32_t{});
        case ValueType::UInt32:
            return f(std::uint32_t{});
        case ValueType::Float32:
            return f(float{});
        case ValueType::Float64:
            return f(double{});
    }
    throw std::logic_error("value_codec: unknown value type");
}

template <typename T>
T load(const std::byte* p, bool swap) {
    std::byte buffer[sizeof(T)];
    std::memcpy(buffer, p, sizeof(T));
    if (swap) std::reverse(buffer, buffer + sizeof(T));
    T value;
    std::memcpy(&value, buffer, sizeof(T));
    return value;
}

template <typename T>
void store(std::byte* p, T value, bool swap) {
    std::memcpy(p, &value, sizeof(T));
    if (swap) std::reverse(p, p + sizeof(T));
}

template <typename Out>
std::vector<Out> decode(std::span<const std::byte> bytes, ValueType type, ByteOrder order) {
    const std::size_t size = value_size(type);
    if (bytes.size() % size != 0) {
        throw std::invalid_argument("value_codec: byte count is not a multiple of the value size");
    }
    const bool swap = order != native_byte_order();
    std::vector<Out> out(bytes.size() / size);
    with_cpp_type(type, [&](auto tag) {
        using T = decltype(tag);
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = static_cast<Out>(load<T>(bytes.data() + i * size, swap));
        }
    });
    return out;
}

template <typename T, typename In>
bool fits(In value) {
    if constexpr (std::is_floating_point_v<T>) {
        return true;
    } else {
        // Compare in double: every limit of a type up to 32 bits is exact there.
        const double v = static_cast<double>(value);
        return std::isfinite(v) && v == std::trunc(v) &&
               v >= static_cast<double>(std::numeric_limits<T>::min()) &&
               v <= static_cast<double>(std::numeric_limits<T>::max());
    }
}

template <typename In>
std::vector<std::byte> encode(std::span<const In> values, ValueType type, ByteOrder order,
                              const SourceLocation& target) {
    const std::size_t size = value_size(type);
    const bool swap = order != native_byte_order();
    std::vector<std::byte> out(values.size() * size);
    with_cpp_type(type, [&](auto tag) {
        using T = decltype(tag);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!fits<T>(values[i])) {
                std::ostringstream what;
                what.precision(17);
                what << "value " << values[i] << " at index " << i << " does not fit type "
                     << value_type_name(type);
                throw InputError(target, what.str(),
                                 "whole numbers in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                                     std::to_string(std::numeric_limits<T>::max()) + "], or a float type");
            }
            store<T>(out.data() + i * size, static_cast<T>(values[i]), swap);
        }
    });
    return out;
}

}  // namespace

ByteOrder native_byte_order() {
    return std::endian::native == std::endian::big ? ByteOrder::Big : ByteOrder::Little;
}

std::size_t value_size(ValueType type) {
    return with_cpp_type(type, [](auto tag) { return sizeof(tag); });
}

bool is_integer(ValueType type) {
    return with_cpp_type(type, [](auto tag) { return std::is_integral_v<decltype(tag)>; });
}

std::string value_type_name(ValueType type) {
    switch (type) {
        case ValueType::UInt8:
            return "u8";
        case ValueType::Int8:
            return "i8";
        case ValueType::UInt16:
            return "u16";
        case ValueType::Int16:
            return "i16";
        case ValueType::Int32:
            return "i32";
        case ValueType::UInt32:
            return "u32";
        case ValueType::Float32:
            return "f32";
        case ValueType::Float64:
            return "f64";
    }
    return "?";
}

std::vector<float> decode_as_float(std::span<const std::byte> bytes, ValueType type, ByteOrder order) {
    return decode<float>(bytes, type, order);
}

std::vector<double> decode_as_double(std::span<const std::byte> bytes, ValueType type, ByteOrder order) {
    return decode<double>(bytes, type, order);
}

std::uint64_t decode_unsigned(std::span<const std::byte> bytes, ByteOrder order) {
    const bool swap = order != native_byte_order();
    if (bytes.size() == 4) return load<std::uint32_t>(bytes.data(), swap);
    if (bytes.size() == 8) return load<std::uint64_t>(bytes.data(), swap);
    throw std::invalid_argument("value_codec: an unsigned header is 4 or 8 bytes");
}

std::vector<std::byte> encode_values(std::span<const float> values, ValueType type, ByteOrder order,
                                     const SourceLocation& target) {
    return encode<float>(values, type, order, target);
}

std::vector<std::byte> encode_doubles(std::span<const double> values, ValueType type, ByteOrder order,
                                      const SourceLocation& target) {
    return encode<double>(values, type, order, target);
}

void append_unsigned(std::vector<std::byte>& out, std::uint64_t value, std::size_t size, ByteOrder order) {
    const bool swap = order != native_byte_order();
    const std::size_t at = out.size();
    out.resize(at + size);
    if (size == 4) {
        store<std::uint32_t>(out.data() + at, static_cast<std::uint32_t>(value), swap);
    } else if (size == 8) {
        store<std::uint64_t>(out.data() + at, value, swap);
    } else {
        throw std::invalid_argument("value_codec: an unsigned header is 4 or 8 bytes");
    }
}

}  // namespace hexray

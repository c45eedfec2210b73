#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/volume/encodings.h"
#include "io/volume/text_header.h"
#include "io/volume/value_codec.h"
#include "io/volume/volume_test_support.h"

namespace hexray {
namespace {

std::vector<std::byte> bytes_of(std::string_view s) {
    std::vector<std::byte> out(s.size());
    if (!s.empty()) std::memcpy(out.data(), s.data(), s.size());  // memcpy from null is undefined, even for 0 bytes
    return out;
}

TEST(VolumeCodec, Base64MatchesKnownEncodings) {
    EXPECT_EQ(base64_encode(bytes_of("")), "");
    EXPECT_EQ(base64_encode(bytes_of("f")), "Zg==");
    EXPECT_EQ(base64_encode(bytes_of("fo")), "Zm8=");
    EXPECT_EQ(base64_encode(bytes_of("foo")), "Zm9v");
    EXPECT_EQ(base64_encode(bytes_of("foobar")), "Zm9vYmFy");
    EXPECT_EQ(base64_decode("Zm9v YmFy\n"), bytes_of("foobar"));
}

TEST(VolumeCodec, Base64DecodesSeparatelyEncodedStreamsLaidEndToEnd) {
    // VTK encodes a block header and its data as two base64 streams.
    EXPECT_EQ(base64_decode("Zg==Zm8="), bytes_of("ffo"));
    EXPECT_FALSE(base64_decode("Zm9").has_value());
    EXPECT_FALSE(base64_decode("Z===").has_value());
    EXPECT_FALSE(base64_decode("Zm!v").has_value());
}

TEST(VolumeCodec, ZlibAndGzipRoundTripAndRefuseWrongSizes) {
    std::vector<std::byte> data(100000);
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = std::byte((i * 7) % 251);
    for (auto wrapper : {ZlibWrapper::Zlib, ZlibWrapper::Gzip}) {
        const auto packed = compress_bytes(data, wrapper);
        EXPECT_LT(packed.size(), data.size());
        EXPECT_EQ(inflate_bytes(packed, data.size()), data);
        EXPECT_FALSE(inflate_bytes(packed, data.size() - 1).has_value());
        EXPECT_FALSE(inflate_bytes(packed, data.size() + 1).has_value());
        EXPECT_FALSE(inflate_bytes(std::span(packed).first(packed.size() / 2), data.size()));
    }
    EXPECT_EQ(compress_bytes(data, ZlibWrapper::Gzip)[0], std::byte(0x1f));
}

TEST(VolumeCodec, EveryTypeRoundTripsInBothByteOrders) {
    for (ValueType type : testing::kAllValueTypes) {
        const auto values = testing::sample_values(type, 60);
        for (ByteOrder order : {ByteOrder::Little, ByteOrder::Big}) {
            const auto bytes = encode_values(values, type, order, in_file("x"));
            ASSERT_EQ(bytes.size(), values.size() * value_size(type));
            EXPECT_EQ(decode_as_float(bytes, type, order), values) << value_type_name(type);
        }
    }
}

TEST(VolumeCodec, BigEndianBytesAreMostSignificantFirst) {
    const auto bytes =
        encode_values(std::vector<float>{258.0f}, ValueType::UInt16, ByteOrder::Big, in_file("x"));
    EXPECT_EQ(bytes, (std::vector<std::byte>{std::byte(1), std::byte(2)}));
    const auto little =
        encode_values(std::vector<float>{1.0f}, ValueType::Float32, ByteOrder::Little, in_file("x"));
    EXPECT_EQ(little, (std::vector<std::byte>{std::byte(0), std::byte(0), std::byte(0x80), std::byte(0x3f)}));
}

TEST(VolumeCodec, IntegerTypesRefuseValuesTheyCannotHold) {
    testing::expect_input_error(
        [] {
            encode_values(std::vector<float>{1.0f, 256.0f}, ValueType::UInt8, ByteOrder::Little,
                          in_file("out.vti"));
        },
        {"out.vti", "256", "index 1", "u8", "[0, 255]"});
    testing::expect_input_error(
        [] {
            encode_values(std::vector<float>{0.5f}, ValueType::Int16, ByteOrder::Little, in_file("out.vti"));
        },
        {"0.5", "i16"});
    testing::expect_input_error(
        [] {
            encode_values(std::vector<float>{std::nanf("")}, ValueType::Int32, ByteOrder::Little,
                          in_file("out.vti"));
        },
        {"nan", "i32"});
    const auto nan =
        encode_values(std::vector<float>{std::nanf("")}, ValueType::Float64, ByteOrder::Big, in_file("x"));
    EXPECT_TRUE(std::isnan(decode_as_float(nan, ValueType::Float64, ByteOrder::Big)[0]));
}

}  // namespace
}  // namespace hexray

// MetaImage headers written by hand: LOCAL data, byte order, compression.

#include <gtest/gtest.h>

#include "io/volume/encodings.h"
#include "io/volume/file_output.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_test_support.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using testing::temp_path;
using testing::write_text;

std::string raw_values(const std::vector<float>& v, ValueType type, ByteOrder order) {
    return std::string(as_chars(encode_values(v, type, order, in_file("x"))));
}

TEST(MetaImage, LocalDataBigEndianShortsWithOffset) {
    const auto values = testing::sample_values(ValueType::Int16, 2 * 3 * 2);
    const auto path = temp_path("local.mha");
    write_text(path,
               "ObjectType = Image\nNDims = 3\nDimSize = 2 3 2\nElementType = MET_SHORT\n"
               "ElementSpacing = 0.5 1 2\nOffset = 10 -1 3\nBinaryDataByteOrderMSB = True\n"
               "ElementDataFile = LOCAL\n" +
                   raw_values(values, ValueType::Int16, ByteOrder::Big));
    const auto grid = read_volume(path);
    EXPECT_EQ(grid.dims(), (GridDims{2, 3, 2}));
    EXPECT_EQ(grid.node_position(1, 2, 1), glm::dvec3(10.5, 1.0, 5.0));
    EXPECT_EQ(grid.field("scalars").values, values);
}

TEST(MetaImage, CompressedDetachedFloats) {
    const auto values = testing::sample_values(ValueType::Float32, 3 * 2 * 2);
    const auto bytes = encode_values(values, ValueType::Float32, ByteOrder::Little, in_file("x"));
    const auto packed = compress_bytes(bytes, ZlibWrapper::Zlib);
    write_text(temp_path("packed.zraw"), std::string(as_chars(packed)));
    const auto path = temp_path("packed.mhd");
    write_text(path,
               "NDims = 3\nDimSize = 3 2 2\nElementType = MET_FLOAT\nCompressedData = True\n"
               "CompressedDataSize = " +
                   std::to_string(packed.size()) + "\nElementDataFile = packed.zraw\n");
    EXPECT_EQ(read_volume(path).field("scalars").values, values);
}

TEST(MetaImage, TwoDimensionalImageIsOneSliceThick) {
    const auto path = temp_path("slice.mha");
    write_text(path,
               "NDims = 2\nDimSize = 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
               "\x01\x02\x03\x04");
    const auto grid = read_volume(path);
    EXPECT_EQ(grid.dims(), (GridDims{2, 2, 1}));
    EXPECT_EQ(grid.field("scalars").values, (std::vector<float>{1, 2, 3, 4}));
}

TEST(MetaImage, ErrorsNameTheLineAndWhatWasExpected) {
    const auto path = temp_path("bad.mhd");
    write_text(path, "NDims = 3\nDimSize = 2 0 2\nElementType = MET_UCHAR\nElementDataFile = x.raw\n");
    testing::expect_input_error([&] { read_volume(path); }, {"bad.mhd:2", "DimSize", "a whole number >= 1"});
    write_text(path, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\nElementDataFile = x\n");
    testing::expect_input_error([&] { read_volume(path); }, {"bad.mhd:3", "MET_LONG_LONG", "MET_UCHAR"});
    write_text(path, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = none.raw\n");
    testing::expect_input_error([&] { read_volume(path); }, {"bad.mhd:4", "none.raw", "does not exist"});
    write_text(temp_path("short.raw"), "1234567");
    write_text(path, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = short.raw\n");
    testing::expect_input_error([&] { read_volume(path); }, {"bad.mhd:4", "needs 8 bytes", "7 remain"});
    write_text(path,
               "NDims = 3\nDimSize = 2 2 2\nTransformMatrix = 0 1 0 1 0 0 0 0 1\n"
               "ElementType = MET_UCHAR\nElementDataFile = short.raw\n");
    testing::expect_input_error([&] { read_volume(path); }, {"bad.mhd:3", "rotated"});
}

}  // namespace
}  // namespace hexray

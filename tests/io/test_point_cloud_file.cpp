// io/point_cloud_file: CSV and PLY point clouds for `hexray splat`.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "io/point_cloud_file.h"
#include "io/volume/volume_test_support.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::temp_path;
using testing::write_text;

TEST(PointCloudFile, CsvColumnsInAnyOrderAndCase) {
    const auto path = temp_path("cloud.csv");
    write_text(path, "# a comment\r\nmach, Z ,y,X,\"p\"\r\n1.5,3,2,1,9\n\n-2e-1,6,5,+4,8\n");
    const SplatPoints p = read_point_cloud(path, "mach");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p.positions[0], glm::dvec3(1, 2, 3));
    EXPECT_EQ(p.positions[1], glm::dvec3(4, 5, 6));
    EXPECT_EQ(p.values, (std::vector<float>{1.5f, -0.2f}));
    EXPECT_EQ(read_point_cloud(path, "p").values, (std::vector<float>{9.0f, 8.0f}));
}

TEST(PointCloudFile, CsvMistakesAreLocated) {
    const auto path = temp_path("bad.csv");
    write_text(path, "x,y,z,v\n1,2,3,4\n1,2,three,4\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.csv:3:5", "'three' is not a number"});
    write_text(path, "x,y,z,v\n1,2,3\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.csv:2", "a row of 3 values", "4 values"});
    write_text(path, "x,y,v\n1,2,3\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.csv:1", "no column 'z'", "x, y, v"});
    write_text(path, "x,y,z,v\n");
    expect_input_error([&] { read_point_cloud(path, "mach"); }, {"bad.csv:1", "no column 'mach'"});
    write_text(path, "");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.csv", "empty"});
    expect_input_error([&] { read_point_cloud(temp_path("missing.csv"), "v"); }, {"missing.csv", "cannot open"});
}

TEST(PointCloudFile, PlyAsciiSkipsOtherElements) {
    const auto path = temp_path("cloud.ply");
    write_text(path,
               "ply\nformat ascii 1.0\ncomment made by hand\nelement camera 1\nproperty float f\n"
               "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty double temp\n"
               "element face 0\nproperty list uchar int vertex_indices\nend_header\n"
               "0.5\n1 2 3 10.5\n4 5 6 -1\n");
    const SplatPoints p = read_point_cloud(path, "temp");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p.positions[1], glm::dvec3(4, 5, 6));
    EXPECT_EQ(p.values, (std::vector<float>{10.5f, -1.0f}));
}

template <class T>
void append(std::string& bytes, T value, bool big) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
    bytes.append(raw, sizeof(T));
}

std::string binary_ply(bool big, std::size_t vertices_written) {
    std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 2\nproperty uchar tag\nproperty float x\nproperty float y\n"
                    "property float z\nproperty short s\nproperty double v\nend_header\n";
    for (std::size_t n = 0; n < vertices_written; ++n) {
        append<std::uint8_t>(b, 200, big);
        append<float>(b, 1.0f + n, big);
        append<float>(b, 2.0f, big);
        append<float>(b, -3.0f, big);
        append<std::int16_t>(b, static_cast<std::int16_t>(-7 - n), big);
        append<double>(b, 0.25 * n, big);
    }
    return b;
}

TEST(PointCloudFile, PlyBinaryEitherByteOrder) {
    for (bool big : {false, true}) {
        const auto path = temp_path(big ? "big.ply" : "little.ply");
        write_text(path, binary_ply(big, 2));
        const SplatPoints p = read_point_cloud(path, "v");
        ASSERT_EQ(p.size(), 2u);
        EXPECT_EQ(p.positions[1], glm::dvec3(2, 2, -3));
        EXPECT_EQ(p.values, (std::vector<float>{0.0f, 0.25f}));
        EXPECT_EQ(read_point_cloud(path, "s").values, (std::vector<float>{-7.0f, -8.0f}));
        EXPECT_EQ(read_point_cloud(path, "tag").values, (std::vector<float>{200.0f, 200.0f}));
    }
}

// The binary reader reads the header in growing pieces and the vertices a
// block (1 MiB) at a time: a header far longer than the first piece, a
// comment that mentions end_header, an element before the vertices, and
// more vertices than one block holds (the 1.0, 2.0, ... each keeps its
// place).
TEST(PointCloudFile, PlyBinaryLongHeaderAndManyBlocks) {
    std::string b = "ply\nformat binary_little_endian 1.0\n";
    for (int c = 0; c < 400; ++c) b += "comment a long header line, not the end_header one " + std::to_string(c) + "\n";
    const std::size_t count = 150000;  // 16-byte records: more than two blocks
    b += "element camera 1\nproperty double f\nelement vertex " + std::to_string(count) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty float v\nend_header\n";
    ASSERT_GT(b.size(), 8192u);
    append<double>(b, 9.0, false);
    for (std::size_t n = 0; n < count; ++n) {
        append<float>(b, static_cast<float>(n), false);
        append<float>(b, 0.5f, false);
        append<float>(b, -1.0f, false);
        append<float>(b, static_cast<float>(2 * n), false);
    }
    const auto path = temp_path("long.ply");
    write_text(path, b);
    const SplatPoints p = read_point_cloud(path, "v");
    ASSERT_EQ(p.size(), count);
    for (std::size_t n = 0; n < count; n += 7919) {
        EXPECT_EQ(p.positions[n], glm::dvec3(static_cast<double>(n), 0.5, -1.0));
        EXPECT_EQ(p.values[n], static_cast<float>(2 * n));
    }
    EXPECT_EQ(p.positions.back().x, static_cast<double>(count - 1));
}

TEST(PointCloudFile, PlyMistakesAreLocated) {
    const auto path = temp_path("bad.ply");
    write_text(path, binary_ply(false, 1));
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply: byte", "ends inside the vertex data"});
    write_text(path, binary_ply(false, 2));
    expect_input_error([&] { read_point_cloud(path, "mach"); }, {"bad.ply", "no property 'mach'", "tag, x, y, z, s, v"});
    write_text(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                     "property float z\nproperty float v\nend_header\n1 2 q 4\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply:9", "non-number"});
    write_text(path, "ply\nformat ascii 2.0\nelement vertex 1\nproperty half x\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply:4", "unknown property type 'half'"});
    // A huge element count before the vertices ends at the file's end, at once.
    write_text(path, "ply\nformat ascii 1.0\nelement junk 4611686018427387904\nproperty float a\nelement vertex 1\n"
                     "property float x\nproperty float y\nproperty float z\nproperty float v\nend_header\n1\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply:11", "ends before the vertex element"});
    write_text(path, "PLY\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply:1", "not a PLY file"});
    write_text(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
    expect_input_error([&] { read_point_cloud(path, "v"); }, {"bad.ply", "no end_header"});
}

}  // namespace
}  // namespace hexray

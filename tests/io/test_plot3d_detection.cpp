// PLOT3D layout detection and malformed files: overrides, the preference
// among layouts that fit, zero padding, and each kind of bad file with the
// message it must give (file, byte offset or line, what was expected).

#include <gtest/gtest.h>

#include "io/plot3d/plot3d_test_support.h"
#include "io/plot3d_file.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::sample_blocks;
using testing::write_temp;

constexpr Plot3dFormat kLittleStream{
    ByteOrder::Little, false, Plot3dPrecision::float32, false, false, 1, false};
constexpr Plot3dFormat kBigMarkers{ByteOrder::Big, true, Plot3dPrecision::float64, false, false, 1, true};

std::string be_ints(std::initializer_list<std::int32_t> values) {
    testing::Plot3dWriter w({ByteOrder::Big, false, Plot3dPrecision::float32, false, false, 1, false});
    w.ints(values);
    return w.bytes();
}

TEST(Plot3dDetection, OverridesThatAgreeAreAccepted) {
    const auto path = write_temp("agree.xyz", testing::grid_file_bytes(sample_blocks(2), kBigMarkers));
    Plot3dOverrides overrides;
    overrides.byte_order = ByteOrder::Big;
    overrides.record_markers = true;
    overrides.precision = Plot3dPrecision::float64;
    overrides.multi_block = true;
    overrides.iblank = false;
    const auto file = read_plot3d_grid(path, overrides);
    EXPECT_EQ(file.blocks.size(), 2u);
}

TEST(Plot3dDetection, OverridesThatDisagreeAreRefused) {
    const auto path = write_temp("disagree.xyz", testing::grid_file_bytes(sample_blocks(1), kLittleStream));
    Plot3dOverrides overrides;
    overrides.precision = Plot3dPrecision::float64;
    expect_input_error([&] { read_plot3d_grid(path, overrides); },
                       {path.string(), "no PLOT3D grid layout fits this", "float64"});
    Plot3dOverrides big;
    big.byte_order = ByteOrder::Big;
    expect_input_error([&] { read_plot3d_grid(path, big); }, {"big-endian"});
}

TEST(Plot3dDetection, ExactFitWinsOverZeroPaddedFit) {
    // x = 1.5, y = z = 0 as float64: the last 12 bytes are zero, so float32
    // with 12 bytes of padding also fits; the exact float64 fit must win.
    Plot3dFormat f64 = kLittleStream;
    f64.precision = Plot3dPrecision::float64;
    testing::Plot3dWriter w(f64);
    w.ints({1, 1, 1});
    w.reals({1.5, 0.0, 0.0});
    const auto file = read_plot3d_grid(write_temp("exact.xyz", w.bytes()));
    EXPECT_EQ(file.format.precision, Plot3dPrecision::float64);
    EXPECT_EQ(file.blocks.at(0).point(0), glm::dvec3(1.5, 0.0, 0.0));
}

TEST(Plot3dDetection, TrailingZeroPaddingIsAllowed) {
    const auto blocks = sample_blocks(1);
    const auto path =
        write_temp("padded.q", testing::q_file_bytes(blocks, kLittleStream) + std::string(484, '\0'));
    const auto file = read_plot3d_solution(path, std::vector<GridDims>{blocks[0].dims});
    EXPECT_EQ(file.blocks.at(0).density.size(), blocks[0].nodes());
}

TEST(Plot3dMalformed, EmptyFile) {
    const auto path = write_temp("empty.xyz", "");
    expect_input_error([&] { read_plot3d_grid(path); }, {path.string(), "the file is empty"});
}

TEST(Plot3dMalformed, MissingFile) {
    expect_input_error([] { read_plot3d_grid(testing::plot3d_temp_path("no_such_file.xyz")); },
                       {"no_such_file.xyz", "cannot read the file"});
}

TEST(Plot3dMalformed, TruncatedGridNamesTheOffset) {
    std::string bytes = testing::grid_file_bytes(sample_blocks(1), kLittleStream);
    bytes.resize(bytes.size() - 10);
    const auto path = write_temp("truncated.xyz", bytes);
    expect_input_error(
        [&] { read_plot3d_grid(path); },
        {path.string() + ": byte 12:", "little-endian, no record markers, single block, float32",
         "needs 288 bytes here, more than the file holds", "300 bytes"});
}

TEST(Plot3dMalformed, TruncatedQ) {
    std::string bytes = testing::q_file_bytes(sample_blocks(2), kBigMarkers);
    bytes.resize(bytes.size() - 9);
    const auto path = write_temp("truncated.q", bytes);
    expect_input_error([&] { read_plot3d_solution(path, {}); },
                       {path.string() + ": byte", "no PLOT3D Q layout fits"});
}

TEST(Plot3dMalformed, HugeDimsAreRefusedBeforeAllocation) {
    // 2e6^3 nodes: the size saturates instead of wrapping round to something small.
    const auto path = write_temp("huge.xyz", be_ints({2000000, 2000000, 2000000}) + std::string(64, '\1'));
    expect_input_error([&] { read_plot3d_grid(path); },
                       {path.string() + ": byte 12:", "big-endian", "2000000x2000000x2000000",
                        "more than the file holds", "more than 2^64"});
    const auto large = write_temp("large.xyz", be_ints({1000, 1000, 1000}) + std::string(64, '\1'));
    expect_input_error([&] { read_plot3d_grid(large); },
                       {large.string() + ": byte 12:", "needs 12000000000 bytes here"});
}

TEST(Plot3dMalformed, ZeroAndNegativeDims) {
    const auto zero = write_temp("zero.xyz", be_ints({3, 0, 4}) + std::string(48, '\1'));
    expect_input_error([&] { read_plot3d_grid(zero); }, {zero.string() + ": byte", "nj = 0", "nj >= 1"});
    const auto negative = write_temp("negative.xyz", be_ints({-3, 2, 4}) + std::string(48, '\1'));
    expect_input_error([&] { read_plot3d_grid(negative); }, {"ni = -3", "ni >= 1"});
}

TEST(Plot3dMalformed, WrongBlockCount) {
    Plot3dFormat multi = kLittleStream;
    multi.multi_block = true;
    std::string bytes = testing::grid_file_bytes(sample_blocks(2), multi);
    bytes[0] = 3;  // claims three blocks, holds two
    const auto path = write_temp("three_of_two.xyz", bytes);
    expect_input_error([&] { read_plot3d_grid(path); },
                       {path.string() + ": byte", "no PLOT3D grid layout fits"});
    Plot3dOverrides as_multi;
    as_multi.multi_block = true;
    const auto absurd = write_temp("absurd_count.xyz", be_ints({1000000, 2, 2, 2}) + std::string(96, '\1'));
    expect_input_error([&] { read_plot3d_grid(absurd, as_multi); },
                       {absurd.string() + ": byte 4:", "claims 1000000 blocks, more than the file holds"});
    const auto none = write_temp("zero_count.xyz", be_ints({0, 2, 2, 2}) + std::string(96, '\1'));
    expect_input_error([&] { read_plot3d_grid(none, as_multi); }, {"block count 0", "a block count >= 1"});
}

TEST(Plot3dMalformed, TrailingGarbageIsNotPadding) {
    const std::string bytes = testing::grid_file_bytes(sample_blocks(1), kLittleStream);
    const auto path = write_temp("garbage.xyz", bytes + std::string("\0\0\7\0", 4));
    expect_input_error([&] { read_plot3d_grid(path); },
                       {path.string() + ": byte " + std::to_string(bytes.size() + 2) + ":",
                        "4 bytes after the data, ending at byte " + std::to_string(bytes.size()) +
                            ", are not zero padding"});
}

TEST(Plot3dMalformed, TextWhereBinaryIsExpected) {
    const auto prose = write_temp("prose.q", "This is a README, not a PLOT3D file.\n");
    expect_input_error(
        [&] { read_plot3d_solution(prose, {}); },
        {prose.string() + ": byte", "begins with text, \"This is a RE\", not a binary header"});
    const auto ascii = write_temp(
        "ascii_as_binary.xyz",
        testing::grid_file_bytes(
            sample_blocks(1), {ByteOrder::Little, false, Plot3dPrecision::float64, false, true, 1, false}));
    Plot3dOverrides markers;
    markers.record_markers = true;
    expect_input_error([&] { read_plot3d_grid(ascii, markers); },
                       {ascii.string(), "begins like ASCII text, but the overrides ask for binary"});
}

TEST(Plot3dMalformed, AsciiWithMissingNumbers) {
    std::string text = testing::grid_file_bytes(
        sample_blocks(1), {ByteOrder::Little, false, Plot3dPrecision::float64, false, true, 1, false});
    text.resize(text.find_last_of(' ', text.size() - 3));  // drop the last number
    const auto path = write_temp("missing.xyz", text + "\n");
    expect_input_error(
        [&] { read_plot3d_grid(path); },
        {path.string() + ":2:", "the file ends after 74 numbers", "75 numbers, as the header says"});
}

TEST(Plot3dMalformed, AsciiWithWordAmongNumbers) {
    const auto path = write_temp("word.xyz", "2 1 1\n1 2\n3 x\n5 6\n");
    expect_input_error([&] { read_plot3d_grid(path); }, {path.string() + ":3:", "'x' is not a number"});
}

}  // namespace
}  // namespace hexray

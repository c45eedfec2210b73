// io/volume/viper: M §4.6–4.7's VIPER text file, written and read back.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/volume/viper.h"
#include "io/volume/volume_test_support.h"
#include "support/run_hexray.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::temp_path;
using testing::write_text;

// 2 × 2 × 1 nodes, node 2 empty, largest value 3.5: the flag is 7.
RectilinearGrid small_grid() {
    RectilinearGrid grid({0.0, 0.5}, {-1.0, 2.0}, {4.25});
    grid.add_field("density", {1.0f, 3.5f, std::numeric_limits<float>::quiet_NaN(), -2.0f});
    grid.set_valid(2, false);
    return grid;
}

TEST(Viper, TheLayoutIsMsSizesMappedFlagFlagPlanesThenData) {
    const auto path = temp_path("small.viper");
    write_volume(path, small_grid());
    EXPECT_EQ(test::read_whole_file(path),
              "2 2 1\n"
              "1\n"
              "7\n"
              "0\n0.5\n"
              "-1\n2\n"
              "4.25\n"
              "1\n3.5\n7\n-2\n");
}

TEST(Viper, ReadBackTheFlaggedNodesAreEmptyAndTheRestExact) {
    const auto path = temp_path("back.viper");
    const RectilinearGrid grid = small_grid();
    write_volume(path, grid);
    const RectilinearGrid back = read_volume(path);
    ASSERT_EQ(back.dims(), (GridDims{2, 2, 1}));
    EXPECT_EQ(back.planes(1), (std::vector<double>{-1.0, 2.0}));
    EXPECT_EQ(back.validity(), (std::vector<std::uint8_t>{1, 1, 0, 1}));
    const auto& v = back.field("scalars").values;  // VIPER names no field
    EXPECT_EQ(v[0], 1.0f);
    EXPECT_EQ(v[1], 3.5f);
    EXPECT_TRUE(std::isnan(v[2]));
    EXPECT_EQ(v[3], -2.0f);
}

TEST(Viper, FlagIsTwiceTheLargestValueOrAboveANonPositiveOne) {
    EXPECT_EQ(viper_flag_value(3.5f), 7.0f);  // M §4.6
    EXPECT_EQ(viper_flag_value(0.0f), 1.0f);  // 2·0 would be a data value
    EXPECT_EQ(viper_flag_value(-4.0f), -3.0f);
    EXPECT_EQ(viper_flag_value(std::nullopt), 1.0f);
}

TEST(Viper, AnUnmappedGridHasNoFlagLineAndNoEmptyNode) {
    const auto path = temp_path("unmapped.viper");
    write_text(path, "2 1 1\n0\n0\n1\n5\n6\n10\n20\n");
    const RectilinearGrid grid = read_volume(path);
    EXPECT_TRUE(grid.all_valid());
    EXPECT_EQ(grid.field("scalars").values, (std::vector<float>{10.0f, 20.0f}));
}

TEST(Viper, MalformedFilesAreLocatedErrors) {
    const auto truncated = temp_path("truncated.viper");
    write_text(truncated, "2 2 1\n1\n7\n0\n0.5\n-1\n2\n4.25\n1\n3.5\n7\n");
    expect_input_error([&] { read_volume(truncated); }, {"truncated.viper"});
    const auto mapped = temp_path("mapped.viper");
    write_text(mapped, "1 1 1\n2\n0\n0\n0\n1\n");
    expect_input_error([&] { read_volume(mapped); }, {"mapped.viper:2", "the mapped-grid flag is 2"});
    const auto trailing = temp_path("trailing.viper");
    write_text(trailing, "1 1 1\n0\n0\n0\n0\n1\n2\n");
    expect_input_error([&] { read_volume(trailing); }, {"trailing.viper:7", "more values follow the data"});
    const auto huge = temp_path("huge.viper");
    write_text(huge, "100000 100000 100000\n0\n");
    expect_input_error([&] { read_volume(huge); }, {"huge.viper:1", "bytes"});
    const auto bad = temp_path("bad.viper");
    write_text(bad, "1 1 1\n0\n0\n0\nzero\n1\n");
    expect_input_error([&] { read_volume(bad); }, {"bad.viper:5"});
}

TEST(Viper, OneFieldOnly) {
    RectilinearGrid grid = small_grid();
    grid.add_field("pressure", {1.0f, 2.0f, 3.0f, 4.0f});
    VolumeWriteOptions two;
    two.fields = {"density", "pressure"};
    expect_input_error([&] { write_volume(temp_path("two.viper"), grid, two); }, {"VIPER holds one field"});
    VolumeWriteOptions chosen;
    chosen.fields = {"pressure"};
    const auto path = temp_path("chosen.viper");
    write_volume(path, grid, chosen);
    EXPECT_EQ(read_volume(path).field("scalars").values[3], 4.0f);
    EXPECT_FALSE(std::filesystem::exists(temp_path("two.viper")));
}

}  // namespace
}  // namespace hexray

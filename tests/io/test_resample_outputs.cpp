// A resample's output (field with NaN at empty nodes, validity mask) through
// every format `hexray resample` writes, read back by hexray's own readers:
// the same values at valid nodes and the same mask.

#include <gtest/gtest.h>

#include <cmath>

#include "io/volume/volume_test_support.h"
#include "support/run_hexray.h"
#include "io/volume_file.h"
#include "resample/resample_grid.h"

namespace hexray {
namespace {

using testing::temp_path;

// A ball of a non-trivial field in a box: a third of the nodes empty.
RectilinearGrid resampled_ball() {
    const OutputBox box = make_output_box({-1.0, -1.0, -1.0}, {1.0, 1.2, 1.0}, {11, 7, 9}, "test");
    return resample_grid(box, "density", [](const glm::dvec3& p, LocatorHint&) -> std::optional<double> {
        if (glm::dot(p, p) > 1.0) return std::nullopt;
        return 0.3 + std::exp(p.x) * std::sin(3.0 * p.y) + p.z / 7.0;
    });
}

TEST(ResampleOutputs, EveryFormatGivesBackTheValuesAndTheMask) {
    const RectilinearGrid grid = resampled_ball();
    ASSERT_FALSE(grid.all_valid());
    VolumeWriteOptions options;
    options.always_write_mask = true;
    for (const std::string ext : {".vti", ".nrrd", ".vtk", ".viper"}) {
        SCOPED_TRACE(ext);
        const auto path = temp_path("ball" + ext);
        write_volume(path, grid, options);
        const RectilinearGrid back = read_volume(path);
        ASSERT_EQ(back.dims(), grid.dims());
        EXPECT_EQ(back.validity(), grid.validity());
        for (int axis = 0; axis < 3; ++axis)
            for (std::size_t n = 0; n < grid.planes(axis).size(); ++n)
                EXPECT_NEAR(back.planes(axis)[n], grid.planes(axis)[n], 1e-12);
        const auto& expected = grid.field("density").values;
        const auto& actual = back.fields().front().values;  // VIPER calls it "scalars"
        for (std::size_t n = 0; n < expected.size(); ++n) {
            if (grid.is_valid(n))
                EXPECT_EQ(actual[n], expected[n]) << n;
            else
                EXPECT_TRUE(std::isnan(actual[n])) << n;
        }
    }
}

TEST(ResampleOutputs, VtiHoldsTheValidArrayEvenWhenNothingIsEmpty) {
    const OutputBox box = make_output_box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {2, 2, 2}, "test");
    const RectilinearGrid full = resample_grid(box, "f", [](const glm::dvec3&, LocatorHint&) { return 1.0; });
    VolumeWriteOptions options;
    options.always_write_mask = true;
    const auto path = temp_path("full.vti");
    write_volume(path, full, options);
    const std::string text = test::read_whole_file(path);
    EXPECT_NE(text.find("Name=\"valid\""), std::string::npos);
    EXPECT_NE(text.find("type=\"UInt8\""), std::string::npos);
    EXPECT_TRUE(read_volume(path).all_valid());
}

}  // namespace
}  // namespace hexray

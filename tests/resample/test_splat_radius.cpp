// M §4.5's filter radius from the output grid, and the adaptive radii.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "resample/plane_spacing.h"
#include "resample/splat_radius.h"

namespace hexray {
namespace {

TEST(SplatRadius, MeanOfTheSmallestAndLargestCellDimensionTimesM) {
    // Cells 0.25 × 0.5 × 1: (0.25 + 1)/2 = 0.625.
    const std::array<std::vector<double>, 3> planes{constant_planes(0, 1, 5), constant_planes(0, 1, 3),
                                                    constant_planes(0, 2, 3)};
    EXPECT_DOUBLE_EQ(grid_filter_radius(planes, 1.0, "t"), 0.625);
    EXPECT_DOUBLE_EQ(grid_filter_radius(planes, 2.0, "t"), 1.25);
    // Uneven planes: the smallest and largest gap of any axis.
    const std::array<std::vector<double>, 3> uneven{std::vector<double>{0.0, 0.1, 1.0}, std::vector<double>{0.0},
                                                    std::vector<double>{0.0, 0.5}};
    EXPECT_DOUBLE_EQ(grid_filter_radius(uneven, 1.0, "t"), 0.5);
}

TEST(SplatRadius, OneNodeOrABadMultiplierIsAnInputError) {
    const std::array<std::vector<double>, 3> point{std::vector<double>{0.0}, std::vector<double>{0.0},
                                                   std::vector<double>{0.0}};
    EXPECT_THROW(grid_filter_radius(point, 1.0, "--dims"), InputError);
    const std::array<std::vector<double>, 3> ok{constant_planes(0, 1, 2), constant_planes(0, 1, 2),
                                                constant_planes(0, 1, 2)};
    EXPECT_THROW(grid_filter_radius(ok, 0.0, "t"), InputError);
    EXPECT_THROW(grid_filter_radius(ok, NAN, "t"), InputError);
}

TEST(SplatRadius, AdaptiveRadiiScaleTheSpacingAndFallBackWhereItIsUnknown) {
    const std::vector<double> spacing{0.5, 0.0, 2.0, NAN};
    EXPECT_EQ(adaptive_radii(spacing, 1.5, 9.0), (std::vector<double>{0.75, 9.0, 3.0, 9.0}));
}

}  // namespace
}  // namespace hexray

// M §4.4's plane spacing, constant and variable, on hand-checked cases.

#include <gtest/gtest.h>

#include "resample/plane_spacing.h"

namespace hexray {
namespace {

TEST(PlaneSpacing, ConstantRunsFromMinToMax) {
    EXPECT_EQ(constant_planes(0.0, 1.0, 5), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
    EXPECT_EQ(constant_planes(2.0, 2.0, 1), (std::vector<double>{2.0}));
}

// Seven unique x over [0, 1], 4 planes asked: 2 bins of 0.5. Bin [0, 0.5)
// holds 0, 0.1, 0.2, 0.3, 0.35 (0.1 twice counts once): bp = 5; bin
// [0.5, 1] holds 0.6 and 1: bp = 2; tp = 7. np = 5/7·4 + 0.5 = 3.36 → 3
// planes at 0, 1/6, 2/6; 2/7·4 + 0.5 = 1.64 → 1 plane at 0.5.
const std::vector<double> kCoords{0.0, 0.1, 0.1, 0.2, 0.3, 0.35, 0.6, 1.0};

TEST(PlaneSpacing, VariableFollowsMsEquationOne) {
    const auto planes = variable_planes(kCoords, 0.0, 1.0, 4, false);
    ASSERT_EQ(planes.size(), 4u);
    EXPECT_EQ(planes[0], 0.0);
    EXPECT_DOUBLE_EQ(planes[1], 0.5 / 3.0);
    EXPECT_DOUBLE_EQ(planes[2], 1.0 / 3.0);
    EXPECT_EQ(planes[3], 0.5);  // the range shrinks: no plane at max
}

TEST(PlaneSpacing, ForceRangeKeepsTheExtremes) {
    const auto planes = variable_planes(kCoords, 0.0, 1.0, 4, true);
    ASSERT_EQ(planes.size(), 5u);
    EXPECT_EQ(planes.front(), 0.0);
    EXPECT_EQ(planes.back(), 1.0);
    // An empty first bin loses the minimum without -f and keeps it with.
    const std::vector<double> high{0.8, 0.9, 1.0};
    EXPECT_GT(variable_planes(high, 0.0, 1.0, 4, false).front(), 0.0);
    const auto forced = variable_planes(high, 0.0, 1.0, 4, true);
    EXPECT_EQ(forced.front(), 0.0);
    EXPECT_EQ(forced.back(), 1.0);
}

TEST(PlaneSpacing, VariableConcentratesPlanesWhereTheDataIs) {
    // 90 unique values in [0, 0.1), 10 in [0.9, 1): 10 bins for 20 planes.
    std::vector<double> c;
    for (int n = 0; n < 90; ++n) c.push_back(n / 900.0);
    for (int n = 0; n < 10; ++n) c.push_back(0.905 + n / 100.0);
    const auto planes = variable_planes(c, 0.0, 1.0, 20, false);
    ASSERT_EQ(planes.size(), 20u);  // 90/100·20 + 0.5 → 18, 10/100·20 + 0.5 → 2
    for (std::size_t p = 0; p < 18; ++p) EXPECT_DOUBLE_EQ(planes[p], p * 0.1 / 18.0);
    EXPECT_DOUBLE_EQ(planes[18], 0.9);
    EXPECT_DOUBLE_EQ(planes[19], 0.95);
}

TEST(PlaneSpacing, VariableOnAFlatAxisIsOnePlane) {
    const std::vector<double> c{3.0, 3.0};
    EXPECT_EQ(variable_planes(c, 3.0, 3.0, 8, true), (std::vector<double>{3.0}));
}

}  // namespace
}  // namespace hexray

// resample/output_box: M §4.4's constant plane spacing, which is exactly
// vtkResampleToImage's origin and spacing (VTK 9.1 vtkResampleToImage.cxx:
// origin = bounds min, spacing = (max − min)/(N − 1), 0 for N = 1, node n at
// origin + n·spacing), and R's Interpolate-1/-2 dims.

#include <gtest/gtest.h>

#include "core/error.h"
#include "resample/output_box.h"

namespace hexray {
namespace {

TEST(OutputBox, PlanesStartOnTheLowerFaceAtConstantSpacing) {
    const OutputBox box = make_output_box({0.0, -1.0, 2.0}, {1.0, 1.0, 2.5}, {5, 3, 2}, "test");
    EXPECT_EQ(box.spacing(), glm::dvec3(0.25, 1.0, 0.5));
    EXPECT_EQ(box.planes(0), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
    EXPECT_EQ(box.planes(1), (std::vector<double>{-1.0, 0.0, 1.0}));
    EXPECT_EQ(box.planes(2), (std::vector<double>{2.0, 2.5}));
    EXPECT_EQ(box.node_count(), 30u);
}

TEST(OutputBox, EachPlaneIsVtksOriginPlusIndexTimesSpacingBitForBit) {
    // 0.1 + 3·((0.7 − 0.1)/3) is not 0.7 in doubles; VTK's last plane is the
    // former, and so is ours, so the two grids coincide node for node.
    const OutputBox box = make_output_box({0.1, 0.0, 0.0}, {0.7, 1.0, 1.0}, {4, 2, 2}, "test");
    const double vtk_spacing = (0.7 - 0.1) / 3.0;
    const std::vector<double> x = box.planes(0);
    for (std::size_t n = 0; n < x.size(); ++n) EXPECT_EQ(x[n], 0.1 + static_cast<double>(n) * vtk_spacing) << n;
    EXPECT_EQ(box.node(3, 1, 1), glm::dvec3(x[3], 1.0, 1.0));
}

TEST(OutputBox, TheDefaultBoxIsTheBoundsNudgedInAsVtkNudgesThem) {
    // vtkResampleToImage (VTK 9): vtkBoundingBox::ScaleAboutCenter(1 - 1e-6).
    const OutputBox box = sampled_bounds_box({0.0, -2.0, 10.0}, {1.0, 2.0, 10.0}, {3, 3, 1}, "test");
    const double s = 1.0 - 1.0e-6;
    EXPECT_EQ(box.min, glm::dvec3(0.5 + s * -0.5, 0.0 + s * -2.0, 10.0));
    EXPECT_EQ(box.max, glm::dvec3(0.5 + s * 0.5, 0.0 + s * 2.0, 10.0));
    EXPECT_NEAR(box.min.x, 5e-7, 1e-15);
    EXPECT_EQ(box.spacing().x, (box.max.x - box.min.x) / 2.0);
}

TEST(OutputBox, OnePlaneSitsOnTheLowerFaceWithSpacingZero) {
    const OutputBox box = make_output_box({0.0, 0.0, 3.0}, {1.0, 1.0, 4.0}, {2, 2, 1}, "test");
    EXPECT_EQ(box.spacing().z, 0.0);
    EXPECT_EQ(box.planes(2), std::vector<double>{3.0});
}

TEST(OutputBox, AnEmptyOrBackwardsRangeIsRefusedNamingTheAxis) {
    try {
        make_output_box({0.0, 1.0, 0.0}, {1.0, 1.0, 1.0}, {2, 2, 2}, "--box");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--box: y range [1, 1] is empty"), std::string::npos) << e.what();
    }
    EXPECT_THROW(make_output_box({0.0, 0.0, 1.0}, {1.0, 1.0, 0.0}, {2, 2, 1}, "--box"), InputError);
    EXPECT_THROW(make_output_box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {2, 0, 2}, "--dims"), InputError);
    EXPECT_NO_THROW(make_output_box({0.0, 1.0, 0.0}, {1.0, 1.0, 1.0}, {2, 1, 2}, "--box"));
}

TEST(OutputBox, ScaleMultipliesTheGridsOwnDims) {
    // R's Table 1: the blunt fin's 40×32×32, Interpolate-1 and Interpolate-2.
    EXPECT_EQ(scaled_dims({40, 32, 32}, 1.0), (GridDims{40, 32, 32}));
    EXPECT_EQ(scaled_dims({40, 32, 32}, 2.0), (GridDims{80, 64, 64}));
    EXPECT_EQ(scaled_dims({40, 32, 32}, 0.5), (GridDims{20, 16, 16}));
    EXPECT_EQ(scaled_dims({3, 2, 2}, 0.1), (GridDims{1, 1, 1}));  // never below one plane
    EXPECT_THROW(scaled_dims({40, 32, 32}, 0.0), InputError);
    EXPECT_THROW(scaled_dims({40, 32, 32}, -1.0), InputError);
    EXPECT_THROW(scaled_dims({40, 32, 32}, 1e12), InputError);
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grid/analytic_volume.h"

namespace hexray {
namespace {

TEST(AnalyticVolume, KnowsTheDocumentedNames) {
    const auto names = analytic_volume_names();
    for (const char* name : {"sphere_distance", "linear", "marschner_lobb", "concentric_shells",
                             "cylinder_distance", "cone", "gaussian_blobs", "constant"})
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

TEST(AnalyticVolume, NodeValuesAreTheExactFieldRoundedToFloat) {
    for (const auto& name : analytic_volume_names()) {
        for (bool stretched : {false, true}) {
            const auto grid =
                make_analytic_volume({name, {7, 5, 6}, {-1.0, -0.5, -2.0}, {1.5, 1.0, 0.25}, stretched});
            const auto& values = grid.field("value").values;
            for (std::size_t k = 0; k < 6; ++k)
                for (std::size_t j = 0; j < 5; ++j)
                    for (std::size_t i = 0; i < 7; ++i) {
                        const glm::dvec3 p = grid.node_position(i, j, k);
                        ASSERT_EQ(values[grid.node_index(i, j, k)],
                                  static_cast<float>(analytic_value(name, p)))
                            << name << " at node " << i << "," << j << "," << k;
                    }
            EXPECT_TRUE(grid.all_valid()) << name;
            EXPECT_EQ(grid.field_names(), std::vector<std::string>{"value"});
        }
    }
}

TEST(AnalyticVolume, DimsAndBoundsAreTheRequestedOnes) {
    for (bool stretched : {false, true}) {
        const auto grid =
            make_analytic_volume({"linear", {9, 4, 2}, {-3.0, 0.0, 1.0}, {2.0, 0.7, 1.1}, stretched});
        EXPECT_EQ(grid.dims(), (GridDims{9, 4, 2}));
        EXPECT_EQ(grid.bounds_min(), glm::dvec3(-3.0, 0.0, 1.0));
        EXPECT_EQ(grid.bounds_max(), glm::dvec3(2.0, 0.7, 1.1));
    }
    const auto defaults = make_analytic_volume({"sphere_distance"});
    EXPECT_EQ(defaults.dims(), (GridDims{64, 64, 64}));
    EXPECT_EQ(defaults.bounds_min(), glm::dvec3(-1.0));
    EXPECT_EQ(defaults.bounds_max(), glm::dvec3(1.0));
    EXPECT_TRUE(defaults.is_uniform());
    EXPECT_NEAR(defaults.uniform_spacing().x, 2.0 / 63.0, 1e-15);
}

TEST(AnalyticVolume, StretchedPlanesIncreaseStrictlyAndCrowdTheCentre) {
    const auto grid =
        make_analytic_volume({"gaussian_blobs", {21, 16, 5}, glm::dvec3(-1.0), glm::dvec3(1.0), true});
    EXPECT_FALSE(grid.is_uniform());
    for (int axis = 0; axis < 3; ++axis) {
        const auto& planes = grid.planes(axis);
        for (std::size_t i = 1; i < planes.size(); ++i)
            EXPECT_LT(planes[i - 1], planes[i]) << axis << " " << i;
        const double first_step = planes[1] - planes[0];
        const std::size_t middle = planes.size() / 2;
        const double middle_step = planes[middle] - planes[middle - 1];
        EXPECT_LT(middle_step, first_step) << "axis " << axis;
    }
    // Symmetric about the centre of the box, which an odd count puts on a plane.
    const auto& x = grid.planes(0);
    EXPECT_NEAR(x[10], 0.0, 1e-15);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], -x[x.size() - 1 - i], 1e-14);
}

TEST(AnalyticVolume, FieldsHaveTheirDocumentedValues) {
    EXPECT_DOUBLE_EQ(analytic_value("sphere_distance", {0.3, -0.4, 1.2}), 1.3);
    EXPECT_DOUBLE_EQ(analytic_value("linear", {1.0, 1.0, 1.0}), 6.0);
    EXPECT_DOUBLE_EQ(analytic_value("cylinder_distance", {0.6, 5.0, -0.8}), 1.0);
    EXPECT_DOUBLE_EQ(analytic_value("cone", {0.0, 1.0, 0.0}), 0.5);   // the apex of the c = 0.5 cone
    EXPECT_DOUBLE_EQ(analytic_value("cone", {1.0, -1.0, 0.0}), 0.5);  // and its rim at the bottom
    EXPECT_DOUBLE_EQ(analytic_value("constant", {7.0, 8.0, 9.0}), 1.0);
    // Shell k sits at radius k/4 in any direction.
    for (int shell = 1; shell <= 4; ++shell) {
        const double r = shell / 4.0;
        EXPECT_NEAR(analytic_value("concentric_shells", {r, 0.0, 0.0}), shell, 1e-12);
        EXPECT_NEAR(analytic_value("concentric_shells", glm::dvec3(r / std::sqrt(3.0))), shell, 1e-12);
    }
    // Marschner-Lobb: at the origin rho_r = cos(12 pi) = 1, so (1 + 0.25 * 2) / 2.5.
    EXPECT_NEAR(analytic_value("marschner_lobb", {0.0, 0.0, 0.0}), 0.6, 1e-15);
    EXPECT_NEAR(analytic_value("marschner_lobb", {0.0, 0.0, 1.0}), 0.2, 1e-15);
    EXPECT_GT(analytic_value("gaussian_blobs", {-0.4, -0.3, 0.2}), 1.0);
    EXPECT_LT(analytic_value("gaussian_blobs", {5.0, 5.0, 5.0}), 1e-12);
}

TEST(AnalyticVolume, ConcentricShellsRiseMonotonicallyWithRadius) {
    double previous = analytic_value("concentric_shells", {0.0, 0.0, 0.0});
    for (int step = 1; step <= 400; ++step) {
        const double value = analytic_value("concentric_shells", {0.0, step * 0.004, 0.0});
        EXPECT_GT(value, previous) << "radius " << step * 0.004;
        previous = value;
    }
}

TEST(AnalyticVolume, UnknownNamesAndBadRequestsThrow) {
    try {
        make_analytic_volume({"sphere_distanse"});
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("sphere_distanse"), std::string::npos) << message;
        for (const auto& name : analytic_volume_names())
            EXPECT_NE(message.find(name), std::string::npos) << message;
    }
    EXPECT_THROW(analytic_value("nope", {0.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(make_analytic_volume({"linear", {1, 4, 4}}), std::invalid_argument);
    EXPECT_THROW(make_analytic_volume({"linear", {4, 4, 0}}), std::invalid_argument);
    EXPECT_THROW(make_analytic_volume({"linear", {4, 4, 4}, {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}}),
                 std::invalid_argument);
    EXPECT_THROW(make_analytic_volume({"linear", {4, 4, 4}, {0.0, 0.0, 0.0}, {1.0, std::nan(""), 1.0}}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.h"
#include "grid/rectilinear_grid.h"

namespace hexray {
namespace {

TEST(RectilinearGrid, UniformGridPlacesNodesAtOriginPlusIndexTimesSpacing) {
    const auto grid = RectilinearGrid::uniform({3, 2, 4}, {1.0, -2.0, 0.5}, {0.5, 2.0, 0.25});
    EXPECT_EQ(grid.dims(), (GridDims{3, 2, 4}));
    EXPECT_EQ(grid.node_count(), 24u);
    EXPECT_EQ(grid.node_position(2, 1, 3), glm::dvec3(2.0, 0.0, 1.25));
    EXPECT_EQ(grid.bounds_min(), glm::dvec3(1.0, -2.0, 0.5));
    EXPECT_EQ(grid.bounds_max(), glm::dvec3(2.0, 0.0, 1.25));
    EXPECT_TRUE(grid.is_uniform());
    EXPECT_EQ(grid.uniform_spacing(), glm::dvec3(0.5, 2.0, 0.25));
}

TEST(RectilinearGrid, NodeIndexRunsXFastestThenYThenZ) {
    const auto grid = RectilinearGrid::uniform({3, 2, 4}, {0, 0, 0}, {1, 1, 1});
    EXPECT_EQ(grid.node_index(0, 0, 0), 0u);
    EXPECT_EQ(grid.node_index(1, 0, 0), 1u);
    EXPECT_EQ(grid.node_index(0, 1, 0), 3u);
    EXPECT_EQ(grid.node_index(0, 0, 1), 6u);
    EXPECT_EQ(grid.node_index(2, 1, 3), 23u);
}

TEST(RectilinearGrid, VariablePlanesAreKeptAndReportedNonUniform) {
    const RectilinearGrid grid({0.0, 0.1, 1.0}, {5.0}, {-1.0, 1.0});
    EXPECT_EQ(grid.planes(0), (std::vector<double>{0.0, 0.1, 1.0}));
    EXPECT_EQ(grid.node_position(1, 0, 1), glm::dvec3(0.1, 5.0, 1.0));
    EXPECT_FALSE(grid.is_uniform());
    EXPECT_THROW(grid.uniform_spacing(), std::logic_error);
    EXPECT_THROW(grid.planes(3), std::out_of_range);
}

TEST(RectilinearGrid, SinglePlaneAxisCountsAsUniformWithUnitSpacing) {
    const RectilinearGrid grid({0.0, 2.0}, {7.0}, {1.0, 2.0, 3.0});
    EXPECT_TRUE(grid.is_uniform());
    EXPECT_EQ(grid.uniform_spacing(), glm::dvec3(2.0, 1.0, 1.0));
}

TEST(RectilinearGrid, RejectsPlanesThatDoNotStrictlyIncrease) {
    EXPECT_THROW(RectilinearGrid({0.0, 0.0}, {0.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(RectilinearGrid({0.0, 1.0}, {2.0, 1.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(RectilinearGrid({0.0}, {}, {0.0}), std::invalid_argument);
    EXPECT_THROW(RectilinearGrid({0.0, std::nan("")}, {0.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(RectilinearGrid::uniform({0, 1, 1}, {0, 0, 0}, {1, 1, 1}), std::invalid_argument);
    EXPECT_THROW(RectilinearGrid::uniform({2, 1, 1}, {0, 0, 0}, {-1, 1, 1}), std::invalid_argument);
    const auto problem = RectilinearGrid::planes_problem({0.0, 2.0, 1.0});
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("plane 2"), std::string::npos) << *problem;
    EXPECT_FALSE(RectilinearGrid::planes_problem({0.0, 1.0}).has_value());
}

TEST(RectilinearGrid, FieldsAreFoundByNameAndSizeChecked) {
    auto grid = RectilinearGrid::uniform({2, 2, 1}, {0, 0, 0}, {1, 1, 1});
    grid.add_field("pressure", {1.0f, 2.0f, 3.0f, 4.0f});
    grid.add_field("mach");
    EXPECT_EQ(grid.field_names(), (std::vector<std::string>{"pressure", "mach"}));
    EXPECT_EQ(grid.field("pressure").values[grid.node_index(1, 1, 0)], 4.0f);
    EXPECT_EQ(grid.field("mach").values, std::vector<float>(4, 0.0f));
    grid.field("mach").values[2] = 0.5f;
    EXPECT_EQ(grid.field("mach").values[2], 0.5f);
    EXPECT_THROW(grid.add_field("pressure"), std::invalid_argument);
    EXPECT_THROW(grid.add_field("short", {1.0f}), std::invalid_argument);
    EXPECT_THROW(grid.add_field(""), std::invalid_argument);
}

TEST(RectilinearGrid, MissingFieldErrorNamesTheFieldAndTheFieldsThereAre) {
    auto grid = RectilinearGrid::uniform({1, 1, 1}, {0, 0, 0}, {1, 1, 1});
    grid.add_field("pressure");
    grid.add_field("mach");
    try {
        (void)grid.field("density");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("'density'"), std::string::npos) << message;
        EXPECT_NE(message.find("'pressure', 'mach'"), std::string::npos) << message;
    }
}

TEST(RectilinearGrid, ValidityMaskStartsAllValidAndMarksEmptyNodes) {
    auto grid = RectilinearGrid::uniform({2, 1, 1}, {0, 0, 0}, {1, 1, 1});
    EXPECT_TRUE(grid.all_valid());
    grid.set_valid(1, false);
    EXPECT_FALSE(grid.is_valid(1));
    EXPECT_TRUE(grid.is_valid(0));
    EXPECT_FALSE(grid.all_valid());
    EXPECT_EQ(grid.validity(), (std::vector<std::uint8_t>{1, 0}));
    grid.set_validity({1, 1});
    EXPECT_TRUE(grid.all_valid());
    EXPECT_THROW(grid.set_validity({1}), std::invalid_argument);
}

}  // namespace
}  // namespace hexray

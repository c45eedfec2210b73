// node_gradients: per-node central differences in index units.

#include <gtest/gtest.h>

#include "grid/node_gradients.h"

namespace hexray {
namespace {

RectilinearGrid grid_of(GridDims d, float (*f)(std::size_t, std::size_t, std::size_t)) {
    RectilinearGrid grid = RectilinearGrid::uniform(d, glm::dvec3(0.0), glm::dvec3(0.5, 2.0, 1.0));
    std::vector<float> values(grid.node_count());
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) values[grid.node_index(i, j, k)] = f(i, j, k);
    grid.add_field("value", std::move(values));
    return grid;
}

TEST(NodeGradients, ALinearFieldHasItsSlopeAtEveryNodeFacesIncluded) {
    const RectilinearGrid grid = grid_of({5, 4, 3}, [](std::size_t i, std::size_t j, std::size_t k) {
        return 1.0f + 2.0f * static_cast<float>(i) + 3.0f * static_cast<float>(j) - 4.0f * static_cast<float>(k);
    });
    const std::vector<float> g = node_gradients(grid, grid.field("value"));
    ASSERT_EQ(g.size(), 3 * grid.node_count());
    for (std::size_t n = 0; n < grid.node_count(); ++n) {
        EXPECT_EQ(g[3 * n], 2.0f);
        EXPECT_EQ(g[3 * n + 1], 3.0f);
        EXPECT_EQ(g[3 * n + 2], -4.0f);
    }
}

TEST(NodeGradients, CentralInsideOneSidedAtTheFaces) {
    const RectilinearGrid grid = grid_of({6, 2, 2}, [](std::size_t i, std::size_t, std::size_t) {
        return static_cast<float>(i * i);
    });
    const std::vector<float> g = node_gradients(grid, grid.field("value"));
    EXPECT_EQ(g[3 * grid.node_index(0, 1, 1)], 1.0f);               // 1 − 0
    for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(g[3 * grid.node_index(i, 0, 1)], 2.0f * static_cast<float>(i));
    EXPECT_EQ(g[3 * grid.node_index(5, 1, 0)], 9.0f);               // 25 − 16
    EXPECT_EQ(g[3 * grid.node_index(3, 1, 0) + 1], 0.0f);
}

TEST(NodeGradients, ASinglePlaneAxisHasNoSlope) {
    const RectilinearGrid grid = grid_of({3, 3, 1}, [](std::size_t i, std::size_t j, std::size_t) {
        return static_cast<float>(i + 10 * j);
    });
    const std::vector<float> g = node_gradients(grid, grid.field("value"));
    for (std::size_t n = 0; n < grid.node_count(); ++n) {
        EXPECT_EQ(g[3 * n], 1.0f);
        EXPECT_EQ(g[3 * n + 1], 10.0f);
        EXPECT_EQ(g[3 * n + 2], 0.0f);
    }
}

}  // namespace
}  // namespace hexray

// The input spacing --adaptive-radius scales: edges at a structured node,
// the k-th nearest neighbour in a cloud.

#include <gtest/gtest.h>

#include <cmath>

#include "resample/carving.h"
#include "resample/local_spacing.h"

namespace hexray {
namespace {

// Nodes at x = i·hx, y = j·hy, z = k·hz.
CurvilinearGrid lattice(GridDims d, glm::dvec3 h) {
    std::vector<glm::dvec3> p;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) p.push_back(glm::dvec3(i, j, k) * h);
    return CurvilinearGrid(d, std::move(p));
}

TEST(LocalSpacing, StructuredIsTheMeanOfTheShortestAndLongestEdge) {
    const CurvilinearGrid g = lattice({4, 4, 4}, {0.1, 0.2, 0.7});
    EXPECT_DOUBLE_EQ(structured_node_spacing(g, all_cells(g.dims()), 1, 1, 1), 0.4);
    EXPECT_DOUBLE_EQ(structured_node_spacing(g, all_cells(g.dims()), 0, 0, 0), 0.4);  // a corner has 3 edges
    // Carved to one k-plane: no k edges, so (0.1 + 0.2)/2.
    const CellRange plane{0, 3, 0, 3, 2, 2};
    EXPECT_DOUBLE_EQ(structured_node_spacing(g, plane, 1, 1, 2), 0.15);
}

TEST(LocalSpacing, StructuredLeavesOutCollapsedEdgesAndInvalidNeighbours) {
    CurvilinearGrid g = lattice({3, 2, 2}, {1.0, 1.0, 1.0});
    std::vector<glm::dvec3> p = g.points();
    p[g.node_index(1, 0, 0)] = p[g.node_index(0, 0, 0)];  // collapse the i edge at node (0, 0, 0)
    CurvilinearGrid collapsed({3, 2, 2}, p);
    EXPECT_DOUBLE_EQ(structured_node_spacing(collapsed, all_cells(collapsed.dims()), 0, 0, 0), 1.0);
    g.set_valid(g.node_index(1, 0, 0), false);
    g.set_valid(g.node_index(0, 1, 0), false);
    g.set_valid(g.node_index(0, 0, 1), false);
    EXPECT_EQ(structured_node_spacing(g, all_cells(g.dims()), 0, 0, 0), 0.0);  // no edge left: unknown
}

TEST(LocalSpacing, CloudIsTheDistanceToTheKthNearestOtherPoint) {
    // A 5³ lattice of spacing 0.5: the centre's 6 face neighbours lie at 0.5,
    // its 12 edge neighbours at 0.5√2, so the 8th nearest is at 0.5√2.
    std::vector<glm::dvec3> p;
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) p.push_back(glm::dvec3(i, j, k) * 0.5);
    const auto s = cloud_point_spacing(p);
    EXPECT_DOUBLE_EQ(s[62], 0.5 * std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(cloud_point_spacing(p, 6)[62], 0.5);
    // A corner: 3 at 0.5, 3 at 0.5√2, 1 at 0.5√3, then 3 at 1.0.
    EXPECT_DOUBLE_EQ(s[0], 1.0);
}

TEST(LocalSpacing, ACloudOfKPointsOrFewerHasNoSpacing) {
    const std::vector<glm::dvec3> p(8, glm::dvec3(0.0));
    EXPECT_EQ(cloud_point_spacing(p), std::vector<double>(8, 0.0));
}

}  // namespace
}  // namespace hexray

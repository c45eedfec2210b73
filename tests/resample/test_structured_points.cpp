// A structured grid's nodes as splat points: carving, invalid nodes,
// non-finite values, and rectilinear grids.

#include <gtest/gtest.h>

#include <cmath>

#include "resample/carving.h"
#include "resample/structured_points.h"

namespace hexray {
namespace {

CurvilinearGrid numbered_grid() {
    std::vector<glm::dvec3> p;
    std::vector<float> v;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                p.emplace_back(i, j, k);
                v.push_back(static_cast<float>(i + 10 * j + 100 * k));
            }
    CurvilinearGrid g({3, 3, 3}, std::move(p));
    g.add_field("n", std::move(v));
    return g;
}

TEST(StructuredPoints, CarvedNodesInIFastestOrder) {
    const CurvilinearGrid g = numbered_grid();
    SplatPoints pts;
    std::vector<double> spacing;
    append_structured_points(g, "n", CellRange{1, 2, 0, 1, 2, 2}, pts, &spacing);
    EXPECT_EQ(pts.values, (std::vector<float>{201, 202, 211, 212}));
    EXPECT_EQ(pts.positions[1], glm::dvec3(2, 0, 2));
    EXPECT_EQ(spacing, std::vector<double>(4, 1.0));
}

TEST(StructuredPoints, InvalidNodesAndNonFiniteValuesAreLeftOut) {
    CurvilinearGrid g = numbered_grid();
    g.set_valid(g.node_index(0, 0, 0), false);
    std::vector<float> v = g.field("n").values;
    v[1] = NAN;
    g.add_field("m", v);
    SplatPoints pts;
    append_structured_points(g, "m", all_cells(g.dims()), pts, nullptr);
    EXPECT_EQ(pts.size(), 25u);
    EXPECT_EQ(pts.values.front(), 2.0f);
    EXPECT_TRUE(pts.radii.empty());
}

TEST(StructuredPoints, RectilinearGridKeepsNodesFieldsAndValidity) {
    RectilinearGrid r({0.0, 1.0}, {0.0, 2.0, 5.0}, {1.0});
    r.add_field("f", {1, 2, 3, 4, 5, 6});
    r.set_valid(3, false);
    const CurvilinearGrid c = rectilinear_as_curvilinear(r);
    EXPECT_EQ(c.dims(), (GridDims{2, 3, 1}));
    EXPECT_EQ(c.point(1, 2, 0), glm::dvec3(1.0, 5.0, 1.0));
    EXPECT_EQ(c.field("f").values, r.field("f").values);
    EXPECT_FALSE(c.is_valid(3));
    EXPECT_TRUE(c.is_valid(2));
}

}  // namespace
}  // namespace hexray

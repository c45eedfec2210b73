// Cell checks (grid/cell_checks): hand-made cells, each with one defect, and
// the blunt fin's collapsed line in miniature.

#include <array>
#include <limits>

#include "grid/cell_checks.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

// Corner c of the unit cube sits at (c & 1, c >> 1 & 1, c >> 2 & 1).
std::array<glm::dvec3, 8> unit_cube() {
    std::array<glm::dvec3, 8> p{};
    for (int c = 0; c < 8; ++c)
        p[static_cast<std::size_t>(c)] = glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    return p;
}

// A 2 × 2 × 2 grid (one cell) from its 8 corners, in node order.
CurvilinearGrid one_cell(const std::array<glm::dvec3, 8>& corners) {
    return CurvilinearGrid({2, 2, 2}, std::vector<glm::dvec3>(corners.begin(), corners.end()));
}

std::uint8_t only_flags(const CellClassification& c) { return c.flags.at(0); }
constexpr std::uint8_t bit(CellFlag f) { return static_cast<std::uint8_t>(f); }

TEST(CellChecks, UnitCubeIsFlaggedForNothing) {
    const CellClassification c = classify_cells(one_cell(unit_cube()), Handedness::right);
    ASSERT_EQ(c.total, 1u);
    EXPECT_EQ(only_flags(c), 0);
    EXPECT_EQ(c.degenerate + c.inverted + c.nonplanar_faces + c.nonconvex + c.touches_invalid, 0u);
    EXPECT_EQ(classify_cells(one_cell(unit_cube())).handedness, Handedness::right);
}

TEST(CellChecks, CollapsedEdgeIsDegenerateNotInverted) {
    auto p = unit_cube();
    p[1] = p[0];
    const CellClassification c = classify_cells(one_cell(p), Handedness::right);
    EXPECT_TRUE(c.has(0, CellFlag::degenerate));
    EXPECT_FALSE(c.has(0, CellFlag::inverted));
    EXPECT_EQ(c.degenerate, 1u);
}

TEST(CellChecks, CollinearCornersWithoutZeroEdgeAreDegenerate) {
    // Corner 1 on the k− face's diagonal 0–3, which split_quad uses: the
    // triangle (0, 3, 1) has zero area though no edge has zero length.
    auto p = unit_cube();
    p[1] = glm::dvec3(0.5, 0.5, 0.0);
    const CellClassification c = classify_cells(one_cell(p), Handedness::right);
    EXPECT_TRUE(c.has(0, CellFlag::degenerate));
    EXPECT_FALSE(c.has(0, CellFlag::inverted));
}

TEST(CellChecks, FullyCollapsedCellIsDegenerateNotInverted) {
    std::array<glm::dvec3, 8> p{};
    p.fill(glm::dvec3(2.0, 3.0, 4.0));
    const CellClassification c = classify_cells(one_cell(p), Handedness::right);
    EXPECT_EQ(only_flags(c), bit(CellFlag::degenerate));
}

TEST(CellChecks, MirroredCellIsInvertedAgainstTheGridsHandedness) {
    auto p = unit_cube();
    for (auto& q : p) q.x = -q.x;
    EXPECT_EQ(only_flags(classify_cells(one_cell(p), Handedness::right)), bit(CellFlag::inverted));
    // Alone, a mirrored cell is simply a left-handed grid.
    const CellClassification detected = classify_cells(one_cell(p));
    EXPECT_EQ(detected.handedness, Handedness::left);
    EXPECT_EQ(detected.inverted, 0u);
}

TEST(CellChecks, FoldedGridFlagsOnlyTheInvertedCell) {
    // x planes 0, 1, 0.5, 3: the middle cell runs backwards along i.
    const std::array<double, 4> xs{0.0, 1.0, 0.5, 3.0};
    std::vector<glm::dvec3> points;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (double x : xs) points.emplace_back(x, j, k);
    const CellClassification c = classify_cells(CurvilinearGrid({4, 2, 2}, points));
    EXPECT_EQ(c.handedness, Handedness::right);
    EXPECT_FALSE(c.has(0, CellFlag::inverted));
    EXPECT_TRUE(c.has(1, CellFlag::inverted));
    EXPECT_FALSE(c.has(2, CellFlag::inverted));
    EXPECT_EQ(c.inverted, 1u);
}

TEST(CellChecks, TwistedFaceIsNonplanarButConvex) {
    auto p = unit_cube();
    p[7].z = 1.3;  // the k+ face no longer lies in a plane; i+ and j+ still do
    const CellClassification c = classify_cells(one_cell(p), Handedness::right);
    EXPECT_EQ(only_flags(c), bit(CellFlag::nonplanar_face));
    EXPECT_EQ(c.nonplanar_faces, 1u);
}

TEST(CellChecks, DentedCellIsNonconvex) {
    // Corner 7 pushed in: the k+ face folds inwards along its diagonal 4–7,
    // so the plane of triangle (4, 5, 7) has corner 6 outside and 0–3 inside.
    auto p = unit_cube();
    p[7].z = 0.8;
    const CellClassification c = classify_cells(one_cell(p), Handedness::right);
    EXPECT_TRUE(c.has(0, CellFlag::nonconvex));
    EXPECT_TRUE(c.has(0, CellFlag::nonplanar_face));
    EXPECT_FALSE(c.has(0, CellFlag::inverted));
    EXPECT_FALSE(c.has(0, CellFlag::degenerate));
}

TEST(CellChecks, WedgeWithCollapsedFaceLikeTheBluntFin) {
    // As the blunt fin at k = 0: the j-edges at j = 0 → 1 have zero length for
    // i ≥ 1, so cell 0 loses one edge and cell 1 its whole k− face (a wedge).
    std::vector<glm::dvec3> points;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) {
                const bool collapsed = k == 0 && j == 1 && i >= 1;
                points.emplace_back(i, collapsed ? 0.0 : j, k);
            }
    const CellClassification c = classify_cells(CurvilinearGrid({3, 2, 2}, points));
    EXPECT_EQ(c.handedness, Handedness::right);
    EXPECT_EQ(c.degenerate, 2u);
    EXPECT_EQ(c.inverted, 0u);
    EXPECT_EQ(c.nonconvex, 0u);
}

TEST(CellChecks, InvalidCornersAreReported) {
    std::vector<glm::dvec3> points;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 4; ++i) points.emplace_back(i, j, k);
    points[0].x = std::numeric_limits<double>::quiet_NaN();  // cell 0
    CurvilinearGrid grid({4, 2, 2}, points);
    std::vector<std::int32_t> iblank(grid.node_count(), 1);
    iblank[3] = 0;  // node (3, 0, 0): cell 2
    grid.set_iblank(iblank);
    const CellClassification c = classify_cells(grid);
    EXPECT_EQ(c.flags[0], bit(CellFlag::touches_invalid));
    EXPECT_EQ(c.flags[1], 0);
    EXPECT_EQ(c.flags[2], bit(CellFlag::touches_invalid));
    EXPECT_EQ(c.touches_invalid, 2u);
}

TEST(CellChecks, CellIndexRunsIFastest) {
    const CurvilinearGrid grid({4, 3, 5}, std::vector<glm::dvec3>(60, glm::dvec3(0.0)));
    EXPECT_EQ(cell_linear_index(grid, {2, 1, 3}), 2u + 3u * (1u + 2u * 3u));
}

}  // namespace
}  // namespace hexray

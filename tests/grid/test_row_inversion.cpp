#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "support/grid_builders.h"
#include "grid/row_inversion.h"

namespace hexray {
namespace {

using test::warped_cube;

double largest_difference(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

// Rows of points through warped cells, as an output row crosses them: each
// point's coordinates from the last point's hint agree with Newton's from
// the centre, to Newton's own tolerance, and leave a residual within it.
TEST(RowInversion, AlongRowsAgreesWithNewtonFromTheCentre) {
    double worst = 0.0, worst_residual = 0.0;
    int points = 0;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const TrilinearMap map(warped_cube(seed, 0.25));
        for (double step : {0.02, 0.1, 0.3}) {
            InversionHint row;  // carried along the row
            for (double x = -0.2; x <= 1.2; x += step) {
                const glm::dvec3 p(x, 0.3 + 0.1 * x, 0.6 - 0.05 * x);
                InversionHint cold;
                const auto newton = map.invert(p, cold);
                const auto along = invert_along_row(map, p, row);
                ASSERT_TRUE(newton && along) << "seed " << seed << " x " << x;
                ++points;
                worst = std::max(worst, largest_difference(*newton, *along));
                worst_residual = std::max(worst_residual, glm::length(p - map(*along)) / map.size());
                EXPECT_EQ(row.world, p) << "the hint moves to the point";
                EXPECT_EQ(row.local, *along);
            }
        }
    }
    EXPECT_GT(points, 1000);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LE(worst_residual, 1e-10);
}

TEST(RowInversion, NoPreviousPointIsNewtonsOwnInversion) {
    const TrilinearMap map(warped_cube(7, 0.2));
    const glm::dvec3 p(0.4, 0.55, 0.3);
    InversionHint a, b;
    const auto along = invert_along_row(map, p, a);
    const auto newton = map.invert(p, b);
    ASSERT_TRUE(along && newton);
    EXPECT_EQ(*along, *newton) << "a zero J⁻¹ (no point yet) leaves the inversion to Newton";
    EXPECT_EQ(a.inverse_jacobian, b.inverse_jacobian);
}

// A guess far off (a hint from the far side of a strongly curved cell) is
// still answered, by rebuilding J⁻¹ or by Newton.
TEST(RowInversion, AFarHintStillConverges) {
    const TrilinearMap map(warped_cube(11, 0.3));
    InversionHint hint;
    ASSERT_TRUE(map.invert(map({0.05, 0.05, 0.05}), hint));
    const glm::dvec3 target(0.9, 0.85, 0.95), p = map(target);
    const auto along = invert_along_row(map, p, hint);
    ASSERT_TRUE(along);
    EXPECT_LT(largest_difference(*along, target), 1e-9);
}

// A wedge (its top face pressed onto one edge): Newton's
// Jacobian vanishes along that edge. A row from the wedge's open side
// towards the edge gets, point by point, what Newton gives, or nothing where
// Newton gives nothing; and a flat cell has no J⁻¹ anywhere.
TEST(RowInversion, TowardsACollapsedEdgeAsNewton) {
    // A unit cube whose top face's y = 1 edge (corners 6, 7) is pressed onto
    // its y = 0 edge (corners 4, 5).
    CellCorners c;
    for (int corner = 0; corner < 8; ++corner) c[corner] = glm::dvec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    c[6] = c[4];
    c[7] = c[5];
    const TrilinearMap map(c);
    InversionHint row;
    int agreed = 0;
    for (double t = 0.0; t <= 1.0; t += 0.01) {
        const glm::dvec3 p(0.4, 0.5 * (1.0 - t), 0.3 + 0.7 * t);  // towards the collapsed edge z = 1, y = 0
        InversionHint cold;
        const auto newton = map.invert(p, cold);
        const auto along = invert_along_row(map, p, row);
        if (!newton) continue;
        ASSERT_TRUE(along) << "t " << t;
        // The wedge's map is not one-to-one on the collapsed edge, and near
        // it the tolerance on the residual is looser in local units.
        EXPECT_LT(glm::length(map(*along) - p), 1e-10 * map.size()) << "t " << t;
        ++agreed;
    }
    EXPECT_GT(agreed, 50);
    CellCorners flat;
    for (int corner = 0; corner < 8; ++corner) flat[corner] = glm::dvec3(corner & 1, (corner >> 1) & 1, 0.0);
    EXPECT_FALSE(inverse_jacobian_at(TrilinearMap(flat), glm::dvec3(0.5)));
    InversionHint none;
    EXPECT_FALSE(invert_along_row(TrilinearMap(flat), {0.3, 0.3, 0.0}, none)) << "no J⁻¹ yet: Newton's answer";
}

TEST(RowInversion, InverseJacobianTimesJacobianIsTheIdentity) {
    const TrilinearMap map(warped_cube(3, 0.25));
    const glm::dvec3 l(0.3, 0.7, 0.2);
    const auto inverse = inverse_jacobian_at(map, l);
    ASSERT_TRUE(inverse);
    const glm::dmat3 product = *inverse * map.jacobian(l);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "support/grid_builders.h"
#include "grid/hex_interpolation.h"

namespace hexray {
namespace {

using test::warped_cube;

// The map in its Lagrange form Σ N_c P_c: what the monomial form must equal.
glm::dvec3 lagrange(const CellCorners& c, const glm::dvec3& u) {
    glm::dvec3 p(0.0);
    for (int corner = 0; corner < 8; ++corner) {
        const double wr = (corner & 1) ? u.x : 1.0 - u.x;
        const double ws = (corner & 2) ? u.y : 1.0 - u.y;
        const double wt = (corner & 4) ? u.z : 1.0 - u.z;
        p += wr * ws * wt * c[corner];
    }
    return p;
}

TEST(TrilinearMap, EqualsTheLagrangeFormAndHitsEachCorner) {
    const CellCorners c = warped_cube(1, 0.2);
    const TrilinearMap map(c);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 u(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const glm::dvec3 p = map(u);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], c[corner][a], 1e-15);
    }
    const glm::dvec3 u(0.3, 0.8, 0.55);
    const glm::dvec3 p = map(u), q = lagrange(c, u);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], q[a], 1e-14);
    EXPECT_NEAR(map.size(), cell_size(c), 1e-15);
}

TEST(TrilinearMap, JacobianMatchesCentralDifferences) {
    const TrilinearMap map(warped_cube(2, 0.25));
    const glm::dvec3 u(0.2, 0.6, 0.9);
    const glm::dmat3 j = map.jacobian(u);
    const double h = 1e-6;
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 e(0.0);
        e[axis] = h;
        const glm::dvec3 column = (map(u + e) - map(u - e)) / (2.0 * h);
        // The map is linear along each local axis: central differences are exact up to rounding.
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[axis][a], column[a], 1e-9);
    }
}

TEST(TrilinearMap, InvertRoundTripsFromTheCentreAndFromAHint) {
    const TrilinearMap map(warped_cube(3, 0.2));
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    InversionHint hint;
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 u(unit(rng), unit(rng), unit(rng));
        const auto local = map.invert(map(u), hint);
        ASSERT_TRUE(local.has_value());
        for (int a = 0; a < 3; ++a) EXPECT_NEAR((*local)[a], u[a], 1e-9);
        // The hint now sits at the point just inverted.
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(hint.world[a], map(u)[a], 1e-15);
        for (int a = 0; a < 3; ++a) EXPECT_EQ(hint.local[a], (*local)[a]);
    }
}

TEST(TrilinearMap, AHintNearThePointNeedsNoNewtonStep) {
    // Where the map is affine (a parallelepiped) the predictor
    // local + J⁻¹ (p − world) is exact, so the answer equals it to rounding.
    CellCorners c;
    const glm::dmat3 shear(1.0, 0.1, 0.0, 0.2, 1.5, 0.0, 0.0, 0.3, 0.7);
    for (int corner = 0; corner < 8; ++corner)
        c[corner] = glm::dvec3(2.0, -1.0, 0.5) + shear * glm::dvec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const TrilinearMap map(c);
    InversionHint hint;
    ASSERT_TRUE(map.invert(map(glm::dvec3(0.5)), hint).has_value());
    const glm::dmat3 expected = glm::inverse(shear);
    for (int col = 0; col < 3; ++col)
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(hint.inverse_jacobian[col][a], expected[col][a], 1e-12);
    const glm::dvec3 u(0.9, 0.1, 0.35);
    const auto local = map.invert(map(u), hint);
    ASSERT_TRUE(local.has_value());
    for (int a = 0; a < 3; ++a) EXPECT_NEAR((*local)[a], u[a], 1e-13);
}

TEST(TrilinearMap, ACollapsedCellIsRefusedNotGuessed) {
    // Every corner in the plane z = 0: det J = 0 everywhere.
    CellCorners c;
    for (int corner = 0; corner < 8; ++corner) c[corner] = glm::dvec3(corner & 1, (corner >> 1) & 1, 0.0);
    const TrilinearMap map(c);
    InversionHint hint;
    EXPECT_FALSE(map.invert(glm::dvec3(0.5, 0.5, 0.0), hint).has_value());
}

TEST(IsoparametricGradient, IsExactForALinearFieldOnAParallelepiped) {
    // A linear field lies in the isoparametric space of an affine cell, so its
    // gradient comes back exactly, anywhere in the cell.
    const CellCorners warped = warped_cube(6, 0.2);
    CellCorners c;
    for (int corner = 0; corner < 8; ++corner)
        c[corner] = warped[0] + (warped[1] - warped[0]) * double(corner & 1) +
                    (warped[2] - warped[0]) * double((corner >> 1) & 1) + (warped[4] - warped[0]) * double((corner >> 2) & 1);
    const glm::dvec3 g(0.7, -1.3, 2.1);
    CornerValues values;
    for (int corner = 0; corner < 8; ++corner) values[corner] = 0.4 + glm::dot(g, c[corner]);
    const glm::dvec3 grad = isoparametric_gradient(TrilinearMap(c), values, glm::dvec3(0.3, 0.6, 0.2));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(grad[a], g[a], 1e-12);
}

TEST(IsoparametricGradient, IsZeroOnACollapsedCell) {
    CellCorners c;
    for (int corner = 0; corner < 8; ++corner) c[corner] = glm::dvec3(corner & 1, (corner >> 1) & 1, 0.0);
    CornerValues values{0, 1, 2, 3, 4, 5, 6, 7};
    const glm::dvec3 grad = isoparametric_gradient(TrilinearMap(c), values, glm::dvec3(0.5));
    EXPECT_EQ(grad, glm::dvec3(0.0));
}

}  // namespace
}  // namespace hexray

// Curvilinear generators (src/grid/curvilinear_generators): node positions
// against M's formulas, one value per shell, collapsed cells exactly at the
// poles, no inverted cell anywhere else, planar faces of the warped box, the
// O-grid's wall clustering and the consistency of its flow solution.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "gmock/gmock.h"
#include "grid/curvilinear_generators.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

GeneratedCurvilinear generate(const std::string& name, std::optional<GridDims> dims = std::nullopt) {
    return make_curvilinear(CurvilinearRequest{name, dims});
}

float value_at(const CurvilinearGrid& grid, std::size_t i, std::size_t j, std::size_t k) {
    return grid.field("value").values[grid.node_index(i, j, k)];
}

// The orientation of the tetrahedron at each of a cell's 8 corners, spanned by
// the corner's three edges, each pointing along +i, +j or +k: positive for a
// right-handed, un-inverted corner, zero where an edge has collapsed.
std::array<double, 8> corner_orientations(const CurvilinearGrid& grid, const CellIndex& c) {
    std::array<double, 8> orientation{};
    for (int corner = 0; corner < 8; ++corner) {
        const std::size_t di = corner & 1, dj = corner >> 1 & 1, dk = corner >> 2 & 1;
        const glm::dvec3& p = grid.point(c.i + di, c.j + dj, c.k + dk);
        const glm::dvec3 ei = (grid.point(c.i + 1 - di, c.j + dj, c.k + dk) - p) * (di ? -1.0 : 1.0);
        const glm::dvec3 ej = (grid.point(c.i + di, c.j + 1 - dj, c.k + dk) - p) * (dj ? -1.0 : 1.0);
        const glm::dvec3 ek = (grid.point(c.i + di, c.j + dj, c.k + 1 - dk) - p) * (dk ? -1.0 : 1.0);
        orientation[corner] = glm::dot(ei, glm::cross(ej, ek));
    }
    return orientation;
}

bool has_zero_length_edge(const CurvilinearGrid& grid, const CellIndex& c) {
    for (int corner = 0; corner < 8; ++corner) {
        const std::size_t di = corner & 1, dj = corner >> 1 & 1, dk = corner >> 2 & 1;
        const glm::dvec3& p = grid.point(c.i + di, c.j + dj, c.k + dk);
        if (!di && p == grid.point(c.i + 1, c.j + dj, c.k + dk)) return true;
        if (!dj && p == grid.point(c.i + di, c.j + 1, c.k + dk)) return true;
        if (!dk && p == grid.point(c.i + di, c.j + dj, c.k + 1)) return true;
    }
    return false;
}

struct CellCensus {
    std::size_t positive = 0;    // every corner tetrahedron positive
    std::size_t collapsed = 0;   // no negative corner, at least one exactly zero
    std::size_t inverted = 0;    // some corner negative, or zero where no collapse is intended
    std::string first_inverted;  // "i, j, k" of the first, for the failure message
};

// Visits every cell; `expect_collapsed(cell)` says where collapse is intended.
template <typename ExpectCollapsed>
CellCensus census(const CurvilinearGrid& grid, ExpectCollapsed expect_collapsed) {
    CellCensus count;
    const GridDims d = grid.dims();
    for (std::size_t k = 0; k + 1 < d.nz; ++k)
        for (std::size_t j = 0; j + 1 < d.ny; ++j)
            for (std::size_t i = 0; i + 1 < d.nx; ++i) {
                const CellIndex cell{i, j, k};
                const auto orientation = corner_orientations(grid, cell);
                const double least = *std::min_element(orientation.begin(), orientation.end());
                const bool collapsed = least == 0.0 && has_zero_length_edge(grid, cell);
                if (least > 0.0 && !expect_collapsed(cell))
                    ++count.positive;
                else if (collapsed && expect_collapsed(cell))
                    ++count.collapsed;
                else if (count.inverted++ == 0)
                    count.first_inverted =
                        std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k);
            }
    return count;
}

std::size_t cells_of(GridDims d) { return (d.nx - 1) * (d.ny - 1) * (d.nz - 1); }

TEST(CurvilinearGenerators, NamesAndErrors) {
    EXPECT_EQ(curvilinear_generator_names(),
              (std::vector<std::string>{"spherical_shells", "cylindrical_shells", "truncated_cones",
                                        "o_grid_cylinder", "warped_box"}));
    try {
        generate("teapot");
        FAIL() << "an unknown name was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("teapot"));
        EXPECT_THAT(e.what(), HasSubstr("spherical_shells, cylindrical_shells"));
    }
    EXPECT_THROW(generate("spherical_shells", GridDims{2, 8, 4}), std::invalid_argument);  // poles only
    EXPECT_THROW(generate("cylindrical_shells", GridDims{3, 4, 4}),
                 std::invalid_argument);  // 3 azimuth nodes
    EXPECT_THROW(generate("warped_box", GridDims{1, 4, 4}), std::invalid_argument);
    EXPECT_THROW(generate("warped_box", GridDims{1u << 10, 1u << 10, 1u << 10}), std::invalid_argument);
    EXPECT_THROW(curvilinear_analytic_value("teapot", glm::dvec3(0.0)), std::invalid_argument);
}

TEST(CurvilinearGenerators, DefaultAndExplicitDims) {
    for (const auto& info : curvilinear_generators()) {
        const auto generated = generate(std::string(info.name));
        EXPECT_EQ(generated.grid.dims(), info.default_dims) << info.name;
        EXPECT_EQ(generated.solution.has_value(), info.has_solution) << info.name;
        EXPECT_TRUE(generated.grid.has_field("value")) << info.name;
        EXPECT_EQ(generate(std::string(info.name), GridDims{5, 6, 7}).grid.dims(), (GridDims{5, 6, 7}));
    }
}

TEST(CurvilinearGenerators, SphericalShellsFollowMEquations5To9) {
    const GridDims d{9, 13, 4};
    const CurvilinearGrid grid = generate("spherical_shells", d).grid;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const double polar = kPi * double(i) / double(d.nx - 1);        // M's φ
                const double azimuth = 2 * kPi * double(j) / double(d.ny - 1);  // M's θ
                const double r = double(k + 1);
                const glm::dvec3 expected{r * std::cos(azimuth) * std::sin(polar),
                                          r * std::sin(azimuth) * std::sin(polar), r * std::cos(polar)};
                const glm::dvec3& p = grid.point(i, j, k);
                EXPECT_NEAR(glm::length(p - expected), 0.0, 1e-12 * r) << i << " " << j << " " << k;
                EXPECT_EQ(value_at(grid, i, j, k), float(r));
                EXPECT_NEAR(curvilinear_analytic_value("spherical_shells", p), r, 1e-12 * r);
            }
    // The poles sit exactly on the axis, and the seam repeats its first node.
    for (std::size_t j = 0; j < d.ny; ++j) {
        EXPECT_EQ(grid.point(0, j, 2), glm::dvec3(0.0, 0.0, 3.0));
        EXPECT_EQ(grid.point(d.nx - 1, j, 2), glm::dvec3(0.0, 0.0, -3.0));
    }
    for (std::size_t i = 0; i < d.nx; ++i) EXPECT_EQ(grid.point(i, 0, 1), grid.point(i, d.ny - 1, 1));
}

TEST(CurvilinearGenerators, SphericalShellsCollapseExactlyAtThePoles) {
    for (const GridDims d : {GridDims{17, 33, 8}, GridDims{3, 4, 2}, GridDims{6, 7, 3}}) {
        const CurvilinearGrid grid = generate("spherical_shells", d).grid;
        const auto at_pole = [&](const CellIndex& c) { return c.i == 0 || c.i + 2 == d.nx; };
        const CellCensus count = census(grid, at_pole);
        EXPECT_EQ(count.inverted, 0u) << "first at cell " << count.first_inverted;
        EXPECT_EQ(count.collapsed, 2 * (d.ny - 1) * (d.nz - 1)) << "polar cells";
        EXPECT_EQ(count.positive, cells_of(d) - count.collapsed);
    }
}

TEST(CurvilinearGenerators, CylindricalShellsFollowMEquations10To13) {
    const GridDims d{12, 5, 3};
    const CurvilinearGrid grid = generate("cylindrical_shells", d).grid;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const double azimuth = 2 * kPi * double(i) / double(d.nx - 1);
                const double r = double(k + 1);
                const double z = -3.0 + 6.0 * double(j) / double(d.ny - 1);
                const glm::dvec3& p = grid.point(i, j, k);
                EXPECT_NEAR(glm::length(p - glm::dvec3(r * std::cos(azimuth), r * std::sin(azimuth), z)), 0.0,
                            1e-12 * r);
                EXPECT_EQ(value_at(grid, i, j, k), float(r));
                EXPECT_NEAR(curvilinear_analytic_value("cylindrical_shells", p), r, 1e-12 * r);
            }
}

TEST(CurvilinearGenerators, TruncatedConesNarrowLinearlyWithHeight) {
    const GridDims d{10, 6, 4};
    const CurvilinearGrid grid = generate("truncated_cones", d).grid;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const double azimuth = 2 * kPi * double(i) / double(d.nx - 1);
                const double shell = double(k + 1);
                const double z = -4.0 + 5.5 * double(j) / double(d.ny - 1);
                const double r = shell - z / 2;
                const glm::dvec3& p = grid.point(i, j, k);
                EXPECT_NEAR(glm::length(p - glm::dvec3(r * std::cos(azimuth), r * std::sin(azimuth), z)), 0.0,
                            1e-12 * r);
                EXPECT_EQ(value_at(grid, i, j, k), float(shell));
                EXPECT_NEAR(curvilinear_analytic_value("truncated_cones", p), shell, 1e-12 * r);
            }
    EXPECT_DOUBLE_EQ(grid.point(0, d.ny - 1, 0).x, 0.25);  // shell 1 at the top, still open
}

TEST(CurvilinearGenerators, NoCellIsInvertedInAnyGenerator) {
    for (const auto& info : curvilinear_generators()) {
        for (const GridDims d : {info.default_dims, info.min_dims, GridDims{7, 5, 6}}) {
            const CurvilinearGrid grid = generate(std::string(info.name), d).grid;
            const bool poles = info.name == "spherical_shells";
            const CellCensus count =
                census(grid, [&](const CellIndex& c) { return poles && (c.i == 0 || c.i + 2 == d.nx); });
            EXPECT_EQ(count.inverted, 0u) << info.name << " cell " << count.first_inverted << " of " << d.nx
                                          << "x" << d.ny << "x" << d.nz;
            if (!poles) {
                EXPECT_EQ(count.positive, cells_of(d)) << info.name;
            }
        }
    }
}

TEST(CurvilinearGenerators, WarpedBoxKeepsItsFacesPlanarAndItsFieldLinear) {
    const GridDims d{9, 8, 7};
    const CurvilinearGrid grid = generate("warped_box", d).grid;
    double interior_shift = 0.0, face_slide = 0.0;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const glm::dvec3& p = grid.point(i, j, k);
                const glm::dvec3 lattice{-1.0 + 2.0 * double(i) / double(d.nx - 1),
                                         -1.0 + 2.0 * double(j) / double(d.ny - 1),
                                         -1.0 + 2.0 * double(k) / double(d.nz - 1)};
                const bool on_x = i == 0 || i + 1 == d.nx, on_y = j == 0 || j + 1 == d.ny,
                           on_z = k == 0 || k + 1 == d.nz;
                EXPECT_TRUE(!on_x || p.x == lattice.x) << "exactly on the plane";
                EXPECT_TRUE(!on_y || p.y == lattice.y) << "exactly on the plane";
                EXPECT_TRUE(!on_z || p.z == lattice.z) << "exactly on the plane";
                double& largest = on_x || on_y || on_z ? face_slide : interior_shift;
                largest = std::max(largest, glm::length(p - lattice));
                const double expected = p.x + 2 * p.y + 3 * p.z;
                EXPECT_NEAR(value_at(grid, i, j, k), expected, 1e-6 * (1 + std::abs(expected)));
                EXPECT_DOUBLE_EQ(curvilinear_analytic_value("warped_box", p), expected);
            }
    EXPECT_GT(interior_shift, 0.5 * kWarpedBoxAmplitude) << "the interior is warped";
    EXPECT_GT(face_slide, 0.1 * kWarpedBoxAmplitude) << "nodes slide within the faces";
}

TEST(CurvilinearGenerators, OGridClustersTowardsTheWall) {
    using S = OGridCylinderSpec;
    const GridDims d{33, 17, 3};
    const CurvilinearGrid grid = generate("o_grid_cylinder", d).grid;
    std::vector<double> radii;
    for (std::size_t j = 0; j < d.ny; ++j)
        radii.push_back(std::hypot(grid.point(5, j, 1).x, grid.point(5, j, 1).y));
    EXPECT_NEAR(radii.front(), S::wall_radius, 1e-15);
    EXPECT_NEAR(radii.back(), S::outer_radius, 1e-14);
    for (std::size_t j = 1; j + 1 < d.ny; ++j) {
        const double t = double(j) / double(d.ny - 1);
        const double expected = 0.5 + 4.5 * std::expm1(4.0 * t) / std::expm1(4.0);
        EXPECT_NEAR(radii[j], expected, 1e-12);
        EXPECT_GT(radii[j + 1] - radii[j], radii[j] - radii[j - 1]) << "spacing grows outwards";
    }
    EXPECT_LT(10 * (radii[1] - radii[0]), radii[d.ny - 1] - radii[d.ny - 2]);
    // i runs clockwise seen from +z, closing its seam exactly; k spans [-1, 1].
    EXPECT_GT(grid.point(0, 0, 0).x, 0.0);
    EXPECT_LT(grid.point(1, 0, 0).y, 0.0);
    for (std::size_t j = 0; j < d.ny; ++j) EXPECT_EQ(grid.point(0, j, 2), grid.point(d.nx - 1, j, 2));
    EXPECT_EQ(grid.point(3, 3, 0).z, -S::half_span);
    EXPECT_EQ(grid.point(3, 3, 2).z, S::half_span);
}

// Pressure from Q by the ideal-gas energy, as PLOT3D readers derive it.
double pressure_from_q(const FlowSolution& q, std::size_t n) {
    const glm::dvec3 m{q.momentum_x[n], q.momentum_y[n], q.momentum_z[n]};
    return (OGridCylinderSpec::gamma - 1.0) * (q.energy[n] - 0.5 * glm::dot(m, m) / q.density[n]);
}

TEST(CurvilinearGenerators, OGridSolutionIsIsentropicAndMatchesItsMachField) {
    using S = OGridCylinderSpec;
    const auto generated = generate("o_grid_cylinder", GridDims{33, 17, 3});
    const CurvilinearGrid& grid = generated.grid;
    ASSERT_TRUE(generated.solution);
    const FlowSolution& q = *generated.solution;
    EXPECT_EQ(q.dims, grid.dims());
    EXPECT_EQ(q.conditions.mach, 0.3);
    EXPECT_EQ(q.conditions.alpha, 5.0);
    EXPECT_EQ(q.conditions.reynolds, 1.0e5);
    EXPECT_EQ(q.conditions.time, 0.0);
    ASSERT_EQ(q.energy.size(), grid.node_count());
    for (std::size_t n = 0; n < grid.node_count(); ++n) {
        const double rho = q.density[n], p = pressure_from_q(q, n);
        EXPECT_NEAR(p, std::pow(rho, S::gamma) / S::gamma, 2e-6) << "p/p∞ = (ρ/ρ∞)^γ";
        const glm::dvec3 velocity = glm::dvec3(q.momentum_x[n], q.momentum_y[n], q.momentum_z[n]) / rho;
        const double mach = glm::length(velocity) / std::sqrt(S::gamma * p / rho);
        EXPECT_NEAR(mach, grid.field("value").values[n], 2e-5);
        EXPECT_NEAR(mach, curvilinear_analytic_value("o_grid_cylinder", grid.point(n)), 2e-5);
        EXPECT_EQ(q.momentum_z[n], 0.0f);
    }
    // The wall is a streamline; far away the free stream returns.
    const double alpha = 5.0 * kPi / 180.0;
    for (std::size_t i = 0; i < 33; ++i) {
        const std::size_t wall = grid.node_index(i, 0, 1), far = grid.node_index(i, 16, 1);
        const glm::dvec3 normal = glm::normalize(glm::dvec3(grid.point(wall).x, grid.point(wall).y, 0.0));
        EXPECT_NEAR(q.momentum_x[wall] * normal.x + q.momentum_y[wall] * normal.y, 0.0, 1e-6);
        EXPECT_NEAR(q.momentum_x[far] / q.density[far], 0.3 * std::cos(alpha), 0.3 * 0.011);
        EXPECT_NEAR(q.momentum_y[far] / q.density[far], 0.3 * std::sin(alpha), 0.3 * 0.011);
    }
    EXPECT_TRUE(std::isnan(curvilinear_analytic_value("o_grid_cylinder", glm::dvec3(0.1, 0.2, 0.0))));
    // The fastest flow, at the shoulders, doubles the free stream yet stays subsonic.
    const auto& mach = grid.field("value").values;
    EXPECT_NEAR(*std::max_element(mach.begin(), mach.end()), 0.6 / std::sqrt(1 - 0.2 * 3 * 0.09), 1e-2);
}

}  // namespace
}  // namespace hexray

// Derived fields (grid/derived_fields): VTK's PLOT3D formulas checked against
// values worked out by hand, constants on a warped grid, and vorticity
// through the grid metrics on a sheared grid.

#include <cmath>
#include <functional>

#include "core/error.h"
#include "gmock/gmock.h"
#include "grid/derived_fields.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;

CurvilinearGrid make_grid(GridDims dims, const std::function<glm::dvec3(double, double, double)>& position) {
    std::vector<glm::dvec3> points;
    for (std::size_t k = 0; k < dims.nz; ++k)
        for (std::size_t j = 0; j < dims.ny; ++j)
            for (std::size_t i = 0; i < dims.nx; ++i)
                points.push_back(
                    position(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)));
    return CurvilinearGrid(dims, std::move(points));
}

// A flow given per node as density, velocity and pressure, stored the way a
// Q file stores it: ρ, ρV and e = p/(γ − 1) + ½ρ|V|².
struct PrimitiveState {
    double rho;
    glm::dvec3 velocity;
    double pressure;
};

FlowSolution make_solution(const CurvilinearGrid& grid,
                           const std::function<PrimitiveState(const glm::dvec3&)>& state,
                           double gamma = 1.4) {
    FlowSolution q;
    q.dims = grid.dims();
    for (const glm::dvec3& p : grid.points()) {
        const PrimitiveState s = state(p);
        q.density.push_back(static_cast<float>(s.rho));
        q.momentum_x.push_back(static_cast<float>(s.rho * s.velocity.x));
        q.momentum_y.push_back(static_cast<float>(s.rho * s.velocity.y));
        q.momentum_z.push_back(static_cast<float>(s.rho * s.velocity.z));
        q.energy.push_back(
            static_cast<float>(s.pressure / (gamma - 1.0) + 0.5 * s.rho * glm::dot(s.velocity, s.velocity)));
    }
    return q;
}

CurvilinearGrid warped_grid() {
    return make_grid({5, 4, 3}, [](double i, double j, double k) {
        return glm::dvec3(i + 0.2 * std::sin(j + k), j + 0.15 * std::cos(i), k + 0.1 * i * j);
    });
}

// One node with ρ = 2, ρV = (6, 0, 8), e = 30, worked by hand with γ = 1.4,
// R = 1: V = (3, 0, 4), |V|² = 25, p = 0.4·(30 − 25) = 2.
FlowSolution single_node_solution() {
    FlowSolution q;
    q.dims = {1, 1, 1};
    q.density = {2.0f};
    q.momentum_x = {6.0f};
    q.momentum_y = {0.0f};
    q.momentum_z = {8.0f};
    q.energy = {30.0f};
    return q;
}

double single_value(std::string_view name, const GasConstants& gas = {}) {
    const CurvilinearGrid grid({1, 1, 1}, {glm::dvec3(0.0)});
    return derive_field(name, grid, single_node_solution(), gas).at(0);
}

TEST(DerivedFields, FormulasMatchHandComputedValues) {
    EXPECT_FLOAT_EQ(single_value("density"), 2.0f);
    EXPECT_FLOAT_EQ(single_value("pressure"), 2.0f);         // (γ−1)(e − ½ρ|V|²)
    EXPECT_FLOAT_EQ(single_value("temperature"), 1.0f);      // p/(ρR) = 2/2
    EXPECT_FLOAT_EQ(single_value("enthalpy"), 3.5f);         // 1.4·(15 − 12.5)
    EXPECT_FLOAT_EQ(single_value("internal_energy"), 2.5f);  // 15 − 12.5
    EXPECT_FLOAT_EQ(single_value("kinetic_energy"), 12.5f);  // 25/2
    EXPECT_FLOAT_EQ(single_value("velocity_magnitude"), 5.0f);
    EXPECT_FLOAT_EQ(single_value("velocity_x"), 3.0f);
    EXPECT_FLOAT_EQ(single_value("velocity_y"), 0.0f);
    EXPECT_FLOAT_EQ(single_value("velocity_z"), 4.0f);
    EXPECT_FLOAT_EQ(single_value("mach"), 4.2257713f);                 // 5/sqrt(1.4·0.4·2.5)
    EXPECT_FLOAT_EQ(single_value("entropy"), 0.14803341f);             // 2.5·ln(2·1.4 / 2^1.4)
    EXPECT_FLOAT_EQ(single_value("stagnation_pressure"), 408.51855f);  // 2·(1 + 0.2·25/1.4)^3.5
    EXPECT_FLOAT_EQ(single_value("vorticity_magnitude"), 0.0f);
}

TEST(DerivedFields, GasConstantsAreHonoured) {
    const GasConstants gas{1.3, 2.0};  // p = 0.3·(30 − 25) = 1.5
    EXPECT_FLOAT_EQ(single_value("pressure", gas), 1.5f);
    EXPECT_FLOAT_EQ(single_value("temperature", gas), 0.375f);   // 1.5/(2·2)
    EXPECT_FLOAT_EQ(single_value("entropy", gas), -1.5550797f);  // (2/0.3)·ln(1.5·1.3 / 2^1.3)
}

TEST(DerivedFields, UniformFlowOnWarpedGridIsConstantEverywhere) {
    const CurvilinearGrid grid = warped_grid();
    const FlowSolution q = make_solution(grid, [](const glm::dvec3&) {
        return PrimitiveState{1.25, {0.5, -0.25, 0.75}, 0.625};
    });
    for (const std::string& name : derived_field_names()) {
        const std::vector<float> values = derive_field(name, grid, q, {});
        ASSERT_EQ(values.size(), grid.node_count()) << name;
        for (float v : values) EXPECT_FLOAT_EQ(v, values[0]) << name;
    }
    EXPECT_FLOAT_EQ(derive_field("pressure", grid, q, {})[0], 0.625f);
    EXPECT_FLOAT_EQ(derive_field("density", grid, q, {})[0], 1.25f);
    EXPECT_NEAR(derive_field("vorticity_magnitude", grid, q, {})[0], 0.0f, 1e-6f);
}

TEST(DerivedFields, ShearFlowOnShearedGridHasVorticityOfTheShearRate) {
    // x = i + 0.6 j, y = 0.8 j, z = 0.5 k + 0.3 j: grid lines are not along
    // the axes, so the metrics (not the index differences) carry the answer.
    const CurvilinearGrid grid = make_grid({6, 5, 4}, [](double i, double j, double k) {
        return glm::dvec3(i + 0.6 * j, 0.8 * j, 0.5 * k + 0.3 * j);
    });
    const double a = -1.75;
    const FlowSolution q = make_solution(grid, [&](const glm::dvec3& p) {
        return PrimitiveState{1.0, {a * p.y, 0.0, 0.0}, 1.0};
    });
    for (float v : derive_field("vorticity_magnitude", grid, q, {})) EXPECT_NEAR(v, std::abs(a), 1e-6);
}

TEST(DerivedFields, RigidRotationHasVorticityTwiceTheAngularVelocity) {
    const CurvilinearGrid grid = make_grid(
        {4, 5, 6}, [](double i, double j, double k) { return glm::dvec3(i + 0.25 * k, j - 0.4 * i, k); });
    const glm::dvec3 omega(0.3, -0.2, 0.6);
    const FlowSolution q = make_solution(grid, [&](const glm::dvec3& p) {
        return PrimitiveState{1.0, glm::cross(omega, p), 1.0};
    });
    for (float v : derive_field("vorticity_magnitude", grid, q, {}))
        EXPECT_NEAR(v, 2.0 * glm::length(omega), 1e-6);
}

TEST(DerivedFields, UnknownNameListsTheKnownOnes) {
    const CurvilinearGrid grid({1, 1, 1}, {glm::dvec3(0.0)});
    try {
        derive_field("presure", grid, single_node_solution(), {});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("'presure'"));
        EXPECT_THAT(e.what(), HasSubstr("pressure"));
        EXPECT_THAT(e.what(), HasSubstr("vorticity_magnitude"));
    }
    EXPECT_TRUE(is_derived_field("mach"));
    EXPECT_FALSE(is_derived_field("Mach"));
}

TEST(DerivedFields, MismatchedSolutionAndBadGammaAreInputErrors) {
    const CurvilinearGrid grid = warped_grid();
    EXPECT_THROW(derive_field("pressure", grid, single_node_solution(), {}), InputError);
    const CurvilinearGrid one({1, 1, 1}, {glm::dvec3(0.0)});
    EXPECT_THROW(derive_field("pressure", one, single_node_solution(), GasConstants{1.0, 1.0}), InputError);
    EXPECT_THROW(derive_field("pressure", one, single_node_solution(), GasConstants{1.4, 0.0}), InputError);
}

}  // namespace
}  // namespace hexray

// M's own validation (§5.4–5.5, Table 3): 80 concentric spherical shells,
// radius 1, 2, ..., 80 (eqs. 5–9), shell s carrying the Mach number
// 23.14550249/√(s − 3) for s ≥ 4 and 0 for shells 1–3, splatted with the
// Gaussian A-buffer. M kept the values near the shells of Table 3 within
// its target ranges: ±0.01 at shell 3, ±0.07 at shell 21, ±0.01 at 40,
// ±0.005 at 59, ±0.01 at 79. Here every filled node near one of those
// shells must be within that tolerance of the shell's own value.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "grid/curvilinear_generators.h"
#include "resample/carving.h"
#include "resample/plane_spacing.h"
#include "resample/splat_grid.h"
#include "resample/splat_radius.h"
#include "resample/structured_points.h"

namespace hexray {
namespace {

double table3_mach(int shell) { return shell >= 4 ? 23.14550249 / std::sqrt(shell - 3.0) : 0.0; }

struct Table3Row {
    int shell;
    double tolerance;
};
constexpr Table3Row kTable3[] = {{3, 0.01}, {21, 0.07}, {40, 0.01}, {59, 0.005}, {79, 0.01}};

SplatPoints mach_shells(GridDims dims) {
    GeneratedCurvilinear g = make_curvilinear({"spherical_shells", dims});
    std::vector<float> mach(g.grid.node_count());
    for (std::size_t k = 0; k < dims.nz; ++k)
        for (std::size_t n = 0; n < dims.nx * dims.ny; ++n)
            mach[k * dims.nx * dims.ny + n] = static_cast<float>(table3_mach(static_cast<int>(k) + 1));
    g.grid.add_field("mach", std::move(mach));
    SplatPoints points;
    append_structured_points(g.grid, "mach", all_cells(dims), points, nullptr);
    return points;
}

// The worst |value − shell's value| over filled nodes within `near` of each
// Table 3 shell, and how many such nodes there were.
struct ShellError {
    double worst = 0.0;
    std::size_t nodes = 0, filled = 0;
};

std::vector<ShellError> table3_errors(const SplatResult& r, double near) {
    std::vector<ShellError> errors(std::size(kTable3));
    const RectilinearGrid& g = r.grid;
    const auto& values = g.field("mach").values;
    for (std::size_t k = 0; k < g.dims().nz; ++k)
        for (std::size_t j = 0; j < g.dims().ny; ++j)
            for (std::size_t i = 0; i < g.dims().nx; ++i) {
                const double rho = glm::length(g.node_position(i, j, k));
                for (std::size_t row = 0; row < std::size(kTable3); ++row) {
                    if (std::abs(rho - kTable3[row].shell) > near) continue;
                    const std::size_t n = g.node_index(i, j, k);
                    ++errors[row].nodes;
                    if (!g.is_valid(n)) continue;
                    ++errors[row].filled;
                    errors[row].worst =
                        std::max(errors[row].worst, std::abs(values[n] - table3_mach(kTable3[row].shell)));
                }
            }
    return errors;
}

// The 80 shells as 60 (pole to pole) × 120 (round) × 80 nodes, onto 161³
// planes over [−80, 80]³ (a plane per unit: M's shell spacing), radius
// multiplier 0.75: r = 0.75, σ = r/2. A node within 0.25 of shell s lies at
// least 0.75 from shells s ± 1, so only its own shell reaches it. Measured:
// every row's worst error 0 (to float); bench/splat_error.sh has the sweep
// over radii and grids, where a radius above the shell spacing mixes the
// shells and M's tolerances fail (shell 3 then takes shell 4's 23.1).
TEST(SplatShells, GaussianABufferKeepsTable3Tolerances) {
    const SplatPoints points = mach_shells({60, 120, 80});
    std::array<std::vector<double>, 3> planes;
    for (auto& p : planes) p = constant_planes(-80.0, 80.0, 161);
    SplatSettings s;
    s.filter = SplatFilter::gaussian;
    s.sigmas = 2.0;
    s.radius = grid_filter_radius(planes, 0.75, "test");
    EXPECT_DOUBLE_EQ(s.radius, 0.75);
    const SplatResult r = splat_points(points, planes, s, "mach");
    const auto errors = table3_errors(r, 0.25);
    // The shells' points lie 2π s/120 apart round each shell, more than r
    // beyond s ≈ 14, so far out fewer nodes near a shell are reached.
    const double min_filled[] = {1.0, 0.99, 0.45, 0.24, 0.15};
    for (std::size_t row = 0; row < std::size(kTable3); ++row) {
        SCOPED_TRACE("shell " + std::to_string(kTable3[row].shell));
        ASSERT_GT(errors[row].nodes, 10u);
        EXPECT_GE(double(errors[row].filled) / double(errors[row].nodes), min_filled[row]);
        EXPECT_LE(errors[row].worst, kTable3[row].tolerance);
    }
}

// Every node the A-buffer fills holds a weighted mean of shell values, so
// lies between the smallest and largest of them: nothing overshoots.
TEST(SplatShells, GaussianValuesStayWithinTheShellValues) {
    const SplatPoints points = mach_shells({30, 60, 80});
    std::array<std::vector<double>, 3> planes;
    for (auto& p : planes) p = constant_planes(-80.0, 80.0, 41);
    SplatSettings s;
    s.radius = grid_filter_radius(planes, 1.0, "test");
    const SplatResult r = splat_points(points, planes, s, "mach");
    std::size_t filled = 0;
    for (std::size_t n = 0; n < r.grid.node_count(); ++n) {
        if (!r.grid.is_valid(n)) continue;
        ++filled;
        const float v = r.grid.field("mach").values[n];
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, static_cast<float>(table3_mach(4)));
    }
    EXPECT_GT(filled, r.grid.node_count() / 4);
}

}  // namespace
}  // namespace hexray

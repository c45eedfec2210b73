#include "grid/curvilinear_generators.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace hexray {
namespace {

constexpr double kPi = std::numbers::pi;

struct Node {
    glm::dvec3 position;
    double value;
};

/// Samples `node(i, j, k)` over the lattice, i fastest, into a grid with the
/// field "value".
template <typename NodeFunction>
CurvilinearGrid sample_lattice(GridDims dims, NodeFunction node) {
    std::vector<glm::dvec3> points;
    std::vector<float> values;
    points.reserve(dims.nx * dims.ny * dims.nz);
    values.reserve(points.capacity());
    for (std::size_t k = 0; k < dims.nz; ++k)
        for (std::size_t j = 0; j < dims.ny; ++j)
            for (std::size_t i = 0; i < dims.nx; ++i) {
                const Node n = node(i, j, k);
                points.push_back(n.position);
                values.push_back(static_cast<float>(n.value));
            }
    CurvilinearGrid grid(dims, std::move(points));
    grid.add_field("value", std::move(values));
    return grid;
}

/// Node n of `count` evenly spaced from lo to hi, both ends exact.
double even_step(std::size_t n, std::size_t count, double lo, double hi) {
    if (n == 0) return lo;
    if (n + 1 == count) return hi;
    const double t = static_cast<double>(n) / static_cast<double>(count - 1);
    return lo + (hi - lo) * t;
}

/// (cos, sin) of node n of `count` round the full circle, turning
/// counter-clockwise for sense +1 and clockwise for −1. The last node repeats
/// the first bit for bit (sin 2π is not 0 in doubles), closing the seam.
glm::dvec2 circle_direction(std::size_t n, std::size_t count, double sense) {
    if (n + 1 == count) n = 0;
    const double angle = sense * 2.0 * kPi * static_cast<double>(n) / static_cast<double>(count - 1);
    return {std::cos(angle), std::sin(angle)};
}

/// (sin φ, cos φ) for the polar angle φ = π n/(count − 1), with the poles
/// exactly on the axis (sin π is not 0 in doubles), so the polar cells are
/// truly collapsed rather than nearly so.
glm::dvec2 polar_sin_cos(std::size_t n, std::size_t count) {
    if (n == 0) return {0.0, 1.0};
    if (n + 1 == count) return {0.0, -1.0};
    const double polar = kPi * static_cast<double>(n) / static_cast<double>(count - 1);
    return {std::sin(polar), std::cos(polar)};
}

/// sin(π t) for t = n/(count − 1): zero exactly at both ends, one bump between.
double end_vanishing_bump(std::size_t n, std::size_t count) {
    if (n == 0 || n + 1 == count) return 0.0;
    return std::sin(kPi * static_cast<double>(n) / static_cast<double>(count - 1));
}

// --- M's fabricated shells ---------------------------------------------------

double sphere_field(const glm::dvec3& p) { return glm::length(p); }
double cylinder_field(const glm::dvec3& p) { return std::hypot(p.x, p.y); }
double cone_field(const glm::dvec3& p) { return std::hypot(p.x, p.y) + 0.5 * p.z; }

GeneratedCurvilinear make_spherical_shells(GridDims dims) {
    return {
        sample_lattice(dims,
                       [&](std::size_t i, std::size_t j, std::size_t k) {
                           const glm::dvec2 polar = polar_sin_cos(i, dims.nx);  // (sin φ, cos φ)
                           const glm::dvec2 azimuth = circle_direction(j, dims.ny, 1.0);
                           const double r = static_cast<double>(k + 1);
                           return Node{r * glm::dvec3(azimuth.x * polar.x, azimuth.y * polar.x, polar.y), r};
                       }),
        std::nullopt};
}

GeneratedCurvilinear make_cylindrical_shells(GridDims dims) {
    const double half_height = static_cast<double>(dims.nz);  // as tall as the outer shell is wide
    return {sample_lattice(dims,
                           [&](std::size_t i, std::size_t j, std::size_t k) {
                               const glm::dvec2 azimuth = circle_direction(i, dims.nx, 1.0);
                               const double z = even_step(j, dims.ny, -half_height, half_height);
                               const double r = static_cast<double>(k + 1);
                               return Node{{r * azimuth.x, r * azimuth.y, z}, r};
                           }),
            std::nullopt};
}

GeneratedCurvilinear make_truncated_cones(GridDims dims) {
    // The top stays below z = 2, where shell 1 would reach its apex.
    const double bottom = -static_cast<double>(dims.nz), top = 1.5;
    return {sample_lattice(dims,
                           [&](std::size_t i, std::size_t j, std::size_t k) {
                               const glm::dvec2 azimuth = circle_direction(i, dims.nx, 1.0);
                               const double z = even_step(j, dims.ny, bottom, top);
                               const double shell = static_cast<double>(k + 1);
                               const double r = shell - 0.5 * z;
                               return Node{{r * azimuth.x, r * azimuth.y, z}, shell};
                           }),
            std::nullopt};
}

// --- The O-grid and its flow ---------------------------------------------------

struct FlowState {
    double density;
    double pressure;
    glm::dvec3 velocity;
    double mach;
};

/// Incompressible potential flow past the cylinder, free stream at angle of
/// attack alpha in the x–y plane: u − iv = U(1 − a²/ζ²) in the stream's frame.
glm::dvec3 potential_flow_velocity(const glm::dvec3& p) {
    using S = OGridCylinderSpec;
    const double alpha = S::alpha_degrees * kPi / 180.0;
    const double c = std::cos(alpha), s = std::sin(alpha);
    const double xs = c * p.x + s * p.y, ys = -s * p.x + c * p.y;  // stream frame
    const double r2 = xs * xs + ys * ys;
    const double a2_over_r4 = S::wall_radius * S::wall_radius / (r2 * r2);
    const double speed = S::mach;  // a∞ = 1, so U∞ = M∞
    const double us = speed * (1.0 - a2_over_r4 * (xs * xs - ys * ys));
    const double vs = -speed * 2.0 * a2_over_r4 * xs * ys;
    return {c * us - s * vs, s * us + c * vs, 0.0};
}

/// Density and pressure from the energy equation and the isentropic
/// relations, with ρ∞ = 1 and a∞ = 1 (so p∞ = 1/γ and T∞ = 1/γ with R = 1):
/// a²/a∞² = 1 + (γ − 1)/2 (M∞² − q²), ρ = (a²)^{1/(γ−1)}, p = ρ a²/γ.
/// Nothing inside the cylinder; wall nodes, whose radius rounding may put a
/// hair inside, still count as on the wall.
std::optional<FlowState> cylinder_flow(const glm::dvec3& p) {
    using S = OGridCylinderSpec;
    if (std::hypot(p.x, p.y) < S::wall_radius * (1.0 - 1e-12)) return std::nullopt;
    const glm::dvec3 velocity = potential_flow_velocity(p);
    const double q2 = glm::dot(velocity, velocity);
    const double sound2 = 1.0 + 0.5 * (S::gamma - 1.0) * (S::mach * S::mach - q2);
    const double density = std::pow(sound2, 1.0 / (S::gamma - 1.0));
    return FlowState{density, density * sound2 / S::gamma, velocity, std::sqrt(q2 / sound2)};
}

double o_grid_field(const glm::dvec3& p) {
    const auto flow = cylinder_flow(p);
    return flow ? flow->mach : std::numeric_limits<double>::quiet_NaN();
}

/// Radial node j: geometric clustering, its smallest step at the wall.
double o_grid_radius(std::size_t j, std::size_t count) {
    using S = OGridCylinderSpec;
    if (j == 0) return S::wall_radius;
    if (j + 1 == count) return S::outer_radius;
    const double t = static_cast<double>(j) / static_cast<double>(count - 1);
    return S::wall_radius +
           (S::outer_radius - S::wall_radius) * std::expm1(S::clustering * t) / std::expm1(S::clustering);
}

/// The PLOT3D Q variables of the flow at every node: ρ, ρu, ρv, ρw and the
/// total energy per unit volume e = p/(γ − 1) + ρq²/2.
FlowSolution o_grid_solution(const CurvilinearGrid& grid) {
    using S = OGridCylinderSpec;
    FlowSolution solution;
    solution.dims = grid.dims();
    solution.conditions = {S::mach, S::alpha_degrees, S::reynolds, S::time};
    for (const glm::dvec3& p : grid.points()) {
        const FlowState flow = cylinder_flow(p).value();  // every node is at or outside the wall
        const glm::dvec3 momentum = flow.density * flow.velocity;
        const double kinetic = 0.5 * flow.density * glm::dot(flow.velocity, flow.velocity);
        solution.density.push_back(static_cast<float>(flow.density));
        solution.momentum_x.push_back(static_cast<float>(momentum.x));
        solution.momentum_y.push_back(static_cast<float>(momentum.y));
        solution.momentum_z.push_back(static_cast<float>(momentum.z));
        solution.energy.push_back(static_cast<float>(flow.pressure / (S::gamma - 1.0) + kinetic));
    }
    return solution;
}

GeneratedCurvilinear make_o_grid_cylinder(GridDims dims) {
    using S = OGridCylinderSpec;
    // i clockwise, j outwards, k along +z: right-handed, as (−θ, r, z) is.
    CurvilinearGrid grid = sample_lattice(dims, [&](std::size_t i, std::size_t j, std::size_t k) {
        const glm::dvec2 around = circle_direction(i, dims.nx, -1.0);
        const double r = o_grid_radius(j, dims.ny);
        const glm::dvec3 p{r * around.x, r * around.y, even_step(k, dims.nz, -S::half_span, S::half_span)};
        return Node{p, o_grid_field(p)};
    });
    FlowSolution solution = o_grid_solution(grid);
    return {std::move(grid), std::move(solution)};
}

// --- The warped box ------------------------------------------------------------

double linear_field(const glm::dvec3& p) { return p.x + 2.0 * p.y + 3.0 * p.z; }

GeneratedCurvilinear make_warped_box(GridDims dims) {
    // Each coordinate's displacement vanishes on its own two faces only, so
    // nodes slide within the faces and the box keeps its six planes.
    const double amplitude = kWarpedBoxAmplitude;
    return {sample_lattice(
                dims,
                [&](std::size_t i, std::size_t j, std::size_t k) {
                    const glm::dvec3 u{even_step(i, dims.nx, -1.0, 1.0), even_step(j, dims.ny, -1.0, 1.0),
                                       even_step(k, dims.nz, -1.0, 1.0)};
                    const glm::dvec3 p{
                        u.x + amplitude * end_vanishing_bump(i, dims.nx) * std::sin(kPi * (u.y + u.z) + 0.5),
                        u.y + amplitude * end_vanishing_bump(j, dims.ny) * std::sin(kPi * (u.z + u.x) + 1.0),
                        u.z + amplitude * end_vanishing_bump(k, dims.nz) * std::sin(kPi * (u.x + u.y) + 1.5)};
                    return Node{p, linear_field(p)};
                }),
            std::nullopt};
}

// --- The registry -------------------------------------------------------------

struct Generator {
    CurvilinearGeneratorInfo info;
    GeneratedCurvilinear (*make)(GridDims);
    double (*field)(const glm::dvec3&);
};

const std::array<Generator, 5>& generator_table() {
    static const std::array<Generator, 5> table{{
        {{"spherical_shells", "i polar angle, j azimuth, k radius", {17, 33, 8}, {3, 4, 2}, false},
         make_spherical_shells,
         sphere_field},
        {{"cylindrical_shells", "i azimuth, j z, k radius", {33, 17, 8}, {4, 2, 2}, false},
         make_cylindrical_shells,
         cylinder_field},
        {{"truncated_cones", "i azimuth, j z, k shell", {33, 17, 8}, {4, 2, 2}, false},
         make_truncated_cones,
         cone_field},
        {{"o_grid_cylinder",
          "i clockwise round the cylinder, j from the wall outwards, k span",
          {65, 33, 5},
          {4, 2, 2},
          true},
         make_o_grid_cylinder,
         o_grid_field},
        {{"warped_box", "i ~x, j ~y, k ~z", {17, 17, 17}, {2, 2, 2}, false}, make_warped_box, linear_field},
    }};
    return table;
}

const Generator& find_generator(std::string_view name) {
    for (const auto& generator : generator_table())
        if (generator.info.name == name) return generator;
    std::string known;
    for (const auto& generator : generator_table()) {
        if (!known.empty()) known += ", ";
        known += generator.info.name;
    }
    throw std::invalid_argument("unknown curvilinear generator \"" + std::string(name) +
                                "\" (expected one of " + known + ")");
}

std::string dims_text(GridDims dims) {
    return std::to_string(dims.nx) + " x " + std::to_string(dims.ny) + " x " + std::to_string(dims.nz);
}

void check_dims(const CurvilinearGeneratorInfo& info, GridDims dims) {
    const std::string where =
        "curvilinear generator \"" + std::string(info.name) + "\": dims " + dims_text(dims);
    const GridDims& least = info.min_dims;
    if (dims.nx < least.nx || dims.ny < least.ny || dims.nz < least.nz)
        throw std::invalid_argument(where + " (expected at least " + dims_text(least) + "; " +
                                    std::string(info.axes) + ")");
    const bool too_many =
        dims.ny > kMaxGeneratedNodes / dims.nx || dims.nz > kMaxGeneratedNodes / (dims.nx * dims.ny);
    if (too_many)
        throw std::invalid_argument(where + " (expected at most " + std::to_string(kMaxGeneratedNodes) +
                                    " nodes)");
}

}  // namespace

const std::vector<CurvilinearGeneratorInfo>& curvilinear_generators() {
    static const std::vector<CurvilinearGeneratorInfo> infos = [] {
        std::vector<CurvilinearGeneratorInfo> all;
        for (const auto& generator : generator_table()) all.push_back(generator.info);
        return all;
    }();
    return infos;
}

std::vector<std::string> curvilinear_generator_names() {
    std::vector<std::string> names;
    for (const auto& generator : generator_table()) names.emplace_back(generator.info.name);
    return names;
}

const CurvilinearGeneratorInfo& curvilinear_generator(std::string_view name) {
    return find_generator(name).info;
}

GeneratedCurvilinear make_curvilinear(const CurvilinearRequest& request) {
    const Generator& generator = find_generator(request.name);
    const GridDims dims = request.dims.value_or(generator.info.default_dims);
    check_dims(generator.info, dims);
    return generator.make(dims);
}

double curvilinear_analytic_value(std::string_view name, const glm::dvec3& p) {
    return find_generator(name).field(p);
}

}  // namespace hexray

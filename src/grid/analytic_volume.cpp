#include "grid/analytic_volume.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexray {
namespace {

using FieldFunction = double (*)(const glm::dvec3&);

double constant_field(const glm::dvec3&) { return 1.0; }
double linear_field(const glm::dvec3& p) { return p.x + 2.0 * p.y + 3.0 * p.z; }
double sphere_distance_field(const glm::dvec3& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }
double cylinder_distance_field(const glm::dvec3& p) { return std::sqrt(p.x * p.x + p.z * p.z); }
double cone_field(const glm::dvec3& p) { return cylinder_distance_field(p) + 0.5 * p.y; }

double concentric_shells_field(const glm::dvec3& p) {
    constexpr double shells_per_unit_radius = 4.0;
    const double u = shells_per_unit_radius * sphere_distance_field(p);
    const double two_pi = 2.0 * std::numbers::pi;
    return u + std::sin(two_pi * u) / two_pi;
}

double marschner_lobb_field(const glm::dvec3& p) {
    constexpr double alpha = 0.25;
    constexpr double f_m = 6.0;
    const double pi = std::numbers::pi;
    const double r = std::sqrt(p.x * p.x + p.y * p.y);
    const double rho_r = std::cos(2.0 * pi * f_m * std::cos(pi * r / 2.0));
    return (1.0 - std::sin(pi * p.z / 2.0) + alpha * (1.0 + rho_r)) / (2.0 * (1.0 + alpha));
}

struct GaussianBump {
    glm::dvec3 centre;
    double height;
    double sigma;
};

double gaussian_blobs_field(const glm::dvec3& p) {
    // Placed by eye: overlapping bumps of unequal size, so isosurfaces merge
    // and split at different values.
    static constexpr std::array<GaussianBump, 4> bumps{{
        {{-0.40, -0.30, 0.20}, 1.0, 0.35},
        {{0.45, 0.25, -0.20}, 0.8, 0.30},
        {{0.10, 0.50, 0.45}, 0.6, 0.25},
        {{-0.20, -0.50, -0.50}, 0.7, 0.30},
    }};
    double sum = 0.0;
    for (const auto& bump : bumps) {
        const glm::dvec3 d = p - bump.centre;
        sum += bump.height * std::exp(-glm::dot(d, d) / (2.0 * bump.sigma * bump.sigma));
    }
    return sum;
}

struct NamedAnalyticField {
    std::string_view name;
    FieldFunction function;
};

constexpr std::array<NamedAnalyticField, 8> analytic_fields{{
    {"constant", constant_field},
    {"linear", linear_field},
    {"sphere_distance", sphere_distance_field},
    {"cylinder_distance", cylinder_distance_field},
    {"cone", cone_field},
    {"concentric_shells", concentric_shells_field},
    {"marschner_lobb", marschner_lobb_field},
    {"gaussian_blobs", gaussian_blobs_field},
}};

FieldFunction find_field(std::string_view name) {
    for (const auto& field : analytic_fields)
        if (field.name == name) return field.function;
    std::string known;
    for (const auto& field : analytic_fields) {
        if (!known.empty()) known += ", ";
        known += field.name;
    }
    throw std::invalid_argument("unknown analytic volume \"" + std::string(name) + "\" (expected one of " +
                                known + ")");
}

/// `count` planes from `lo` to `hi`, the ends exact. Stretched planes follow
/// t(s) = (s + s³)/2 over s in [-1, 1]: its slope is 1/2 at the centre and 2 at
/// the ends, and positive everywhere, so the planes strictly increase.
std::vector<double> axis_planes(std::size_t count, double lo, double hi, bool stretched) {
    std::vector<double> planes(count);
    const double last = static_cast<double>(count - 1);
    for (std::size_t i = 0; i < count; ++i) {
        const double s = 2.0 * static_cast<double>(i) / last - 1.0;
        const double t = stretched ? 0.5 * (s + s * s * s) : s;
        planes[i] = lo + (hi - lo) * (0.5 * (t + 1.0));
    }
    planes.front() = lo;
    planes.back() = hi;
    return planes;
}

void check_request(const AnalyticVolumeRequest& request) {
    const GridDims& dims = request.dims;
    if (dims.nx < 2 || dims.ny < 2 || dims.nz < 2)
        throw std::invalid_argument("analytic volume \"" + request.name + "\": dims " +
                                    std::to_string(dims.nx) + " x " + std::to_string(dims.ny) + " x " +
                                    std::to_string(dims.nz) + " (expected at least 2 nodes per axis)");
    for (int axis = 0; axis < 3; ++axis) {
        const double lo = request.min[axis], hi = request.max[axis];
        if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
            throw std::invalid_argument("analytic volume \"" + request.name + "\": box axis " +
                                        std::to_string(axis) + " runs from " + std::to_string(lo) + " to " +
                                        std::to_string(hi) + " (expected finite min < max)");
    }
}

}  // namespace

RectilinearGrid make_analytic_volume(const AnalyticVolumeRequest& request) {
    const FieldFunction function = find_field(request.name);
    check_request(request);
    const GridDims& dims = request.dims;
    RectilinearGrid grid(axis_planes(dims.nx, request.min.x, request.max.x, request.stretched),
                         axis_planes(dims.ny, request.min.y, request.max.y, request.stretched),
                         axis_planes(dims.nz, request.min.z, request.max.z, request.stretched));
    std::vector<float> values(grid.node_count());
    for (std::size_t k = 0; k < dims.nz; ++k)
        for (std::size_t j = 0; j < dims.ny; ++j)
            for (std::size_t i = 0; i < dims.nx; ++i)
                values[grid.node_index(i, j, k)] = static_cast<float>(function(grid.node_position(i, j, k)));
    grid.add_field("value", std::move(values));
    return grid;
}

std::vector<std::string> analytic_volume_names() {
    std::vector<std::string> names;
    for (const auto& field : analytic_fields) names.emplace_back(field.name);
    return names;
}

double analytic_value(std::string_view name, const glm::dvec3& p) { return find_field(name)(p); }

}  // namespace hexray

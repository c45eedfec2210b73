#include "resample/output_box.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace hexray {
namespace {

std::size_t count(const GridDims& d, int axis) { return axis == 0 ? d.nx : axis == 1 ? d.ny : d.nz; }

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

}  // namespace

glm::dvec3 OutputBox::spacing() const {
    glm::dvec3 s(0.0);
    for (int a = 0; a < 3; ++a) {
        const std::size_t n = count(dims, a);
        s[a] = n == 1 ? 0.0 : (max[a] - min[a]) / static_cast<double>(n - 1);
    }
    return s;
}

std::vector<double> OutputBox::planes(int axis) const {
    const double step = spacing()[axis];
    std::vector<double> out(count(dims, axis));
    for (std::size_t n = 0; n < out.size(); ++n) out[n] = min[axis] + static_cast<double>(n) * step;
    return out;
}

glm::dvec3 OutputBox::node(std::size_t i, std::size_t j, std::size_t k) const {
    const glm::dvec3 s = spacing();
    return {min.x + static_cast<double>(i) * s.x, min.y + static_cast<double>(j) * s.y,
            min.z + static_cast<double>(k) * s.z};
}

OutputBox make_output_box(const glm::dvec3& min, const glm::dvec3& max, GridDims dims, const std::string& what) {
    static constexpr const char* kAxis[] = {"x", "y", "z"};
    if (dims.nx == 0 || dims.ny == 0 || dims.nz == 0)
        throw InputError(what + ": a node count of 0 (expected at least 1 per axis)");
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(min[a]) || !std::isfinite(max[a]))
            throw InputError(what + ": " + kAxis[a] + " range is not finite (expected finite bounds)");
        if (count(dims, a) > 1 && !(min[a] < max[a]))
            throw InputError(what + ": " + kAxis[a] + " range [" + number(min[a]) + ", " + number(max[a]) +
                             "] is empty, yet " + std::to_string(count(dims, a)) +
                             " planes must be spread over it (expected min < max, or 1 plane)");
        if (min[a] > max[a])
            throw InputError(what + ": " + kAxis[a] + " range [" + number(min[a]) + ", " + number(max[a]) +
                             "] runs backwards (expected min <= max)");
    }
    return OutputBox{min, max, dims};
}

OutputBox sampled_bounds_box(const glm::dvec3& min, const glm::dvec3& max, GridDims dims, const std::string& what) {
    // vtkBoundingBox::ScaleAboutCenter's arithmetic, so the boxes agree bit for bit.
    constexpr double kScale = 1.0 - 1.0e-6;
    const glm::dvec3 centre = (min + max) / 2.0;
    return make_output_box(centre + kScale * (min - centre), centre + kScale * (max - centre), dims, what);
}

GridDims scaled_dims(GridDims grid_dims, double scale) {
    if (!(scale > 0.0) || !std::isfinite(scale))
        throw InputError("--scale " + number(scale) + ": not a positive number (expected e.g. 1 or 2)");
    auto scaled = [scale](std::size_t n) {
        const double v = std::round(static_cast<double>(n) * scale);
        if (v > 2147483648.0)
            throw InputError("--scale " + number(scale) + ": " + number(v) +
                             " planes along one axis (expected at most 2^31)");
        return v < 1.0 ? std::size_t{1} : static_cast<std::size_t>(v);
    };
    return {scaled(grid_dims.nx), scaled(grid_dims.ny), scaled(grid_dims.nz)};
}

}  // namespace hexray

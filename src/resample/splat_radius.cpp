#include "resample/splat_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace hexray {

double grid_filter_radius(const std::array<std::vector<double>, 3>& planes, double multiplier, const std::string& what) {
    if (!(multiplier > 0.0) || !std::isfinite(multiplier))
        throw InputError("--radius-multiplier " + std::to_string(multiplier) +
                         ": not a positive number (expected e.g. 1, M's default)");
    double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
    for (const std::vector<double>& axis : planes)
        for (std::size_t p = 1; p < axis.size(); ++p) {
            smallest = std::min(smallest, axis[p] - axis[p - 1]);
            largest = std::max(largest, axis[p] - axis[p - 1]);
        }
    if (!(largest > 0.0))
        throw InputError(what + ": the output grid has a single node, so no cell to size the filter by (expected "
                         "at least 2 planes along some axis)");
    return multiplier * (smallest + largest) / 2.0;
}

std::vector<double> adaptive_radii(std::span<const double> local_spacing, double multiplier, double fallback) {
    std::vector<double> radii(local_spacing.size());
    for (std::size_t p = 0; p < radii.size(); ++p) {
        const double s = local_spacing[p];
        radii[p] = s > 0.0 && std::isfinite(s) ? multiplier * s : fallback;
    }
    return radii;
}

}  // namespace hexray

#pragma once
// A splat's filter radius. M §4.5: one radius for every point,
//     r = M × (smallest + largest cell dimension of the output grid) / 2,
// M the radius multiplier (--radius-multiplier). Past M (its §6, first
// recommendation), --adaptive-radius gives each point its own,
//     r_p = M × s_p,
// s_p the spacing of the input around point p (resample/local_spacing.h);
// a point whose spacing is unknown or zero (a collapsed edge, a repeated
// point) takes the grid's r instead.

#include <array>
#include <span>
#include <string>
#include <vector>

namespace hexray {

/// M × the mean of the smallest and largest gap between neighbouring planes
/// over the axes that have more than one. InputError naming `what` for a
/// grid of one node, or a multiplier that is not positive and finite.
double grid_filter_radius(const std::array<std::vector<double>, 3>& planes, double multiplier, const std::string& what);

/// M × s_p per point; `fallback` where s_p is not positive and finite.
std::vector<double> adaptive_radii(std::span<const double> local_spacing, double multiplier, double fallback);

}  // namespace hexray

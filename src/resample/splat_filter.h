#pragma once
// The filters M's `map` program distributes a point's value with (M §4.5).
//
// A-buffer filters give every node within the radius r of a point a weight
// w(d) (d the node's distance from the point); the node's value is
// Σ w·v / Σ w over the points that reached it:
//   density   w = ((r − d)/r)²            M's eq. 2, the parabolic filter:
//                                         1 at the point, 0 at r
//   gaussian  w = exp(−d²/2σ²), σ = r/N   M's eqs. 3–4, N = --sigmas
// The Z-buffer filter gives no weights: each point assigns its value to the
// corners of the output cell that holds it that lie within r, where it is
// closer than the point that assigned them before (M §4.5, "A Z-buffer
// Method").

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "resample/splat_exp.h"

namespace hexray {

enum class SplatFilter { gaussian, density, zbuffer };

/// "gaussian", "density" or "zbuffer"; nullopt for anything else.
std::optional<SplatFilter> parse_splat_filter(std::string_view name);
std::string_view splat_filter_name(SplatFilter filter);

/// M's eq. 2 at squared distance d2 ≤ radius²: ((r − d)/r)².
inline double density_weight(double d2, double radius) {
    const double t = (radius - std::sqrt(d2)) / radius;
    return t * t;
}

/// The Gaussian's 2σ², σ = radius / sigmas (M's eq. 4): apart from the
/// weight so that a loop over one point's nodes works it out once.
inline double gaussian_two_sigma_squared(double radius, double sigmas) {
    const double sigma = radius / sigmas;
    return 2.0 * sigma * sigma;
}

/// M's eq. 3, exp(−d²/2σ²), by splat_exp (std::exp within 1.5 ulp, inline).
inline double gaussian_weight(double d2, double two_sigma_squared) { return splat_exp(-d2 / two_sigma_squared); }

/// One point's filter: its radius and, for the Gaussian, the number of
/// standard deviations the radius spans.
struct FilterShape {
    SplatFilter filter = SplatFilter::gaussian;
    double radius = 1.0;
    double sigmas = 2.0;

    /// The A-buffer weight of a node at squared distance d2 ≤ radius² from
    /// the point (M's eqs. 2–4). Zero beyond the radius; 1 for the Z-buffer.
    double weight(double d2) const {
        if (d2 > radius * radius) return 0.0;
        switch (filter) {
            case SplatFilter::density: return density_weight(d2, radius);
            case SplatFilter::gaussian: return gaussian_weight(d2, gaussian_two_sigma_squared(radius, sigmas));
            case SplatFilter::zbuffer: break;
        }
        return 1.0;
    }
};

}  // namespace hexray

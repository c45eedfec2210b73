#pragma once
// Newton's inversion of a cell's trilinear map (grid/hex_interpolation.h)
// for the next point of an output row, made cheap. Consecutive nodes of a
// row are a short straight step apart, so the last point's local
// coordinates and inverse Jacobian predict the next point's coordinates
// closely (local + J⁻¹ (p − world), the tangent of the row's curve in local
// space), and the same J⁻¹ corrects what is left: each correction costs one
// evaluation of the map and a 3 × 3 product, where Newton's own step builds
// and inverts the Jacobian. This is the chord method (Newton with a frozen
// Jacobian); where it contracts slowly (the row has moved far through a
// curved cell, or into a neighbour), J⁻¹ is rebuilt at the current iterate,
// which makes that step Newton's. It stops on TrilinearMap::invert's own
// criterion, a residual below 1e-10 of the cell's size, so its coordinates
// agree with Newton's to that accuracy; where it does not converge within a
// few corrections, TrilinearMap::invert decides.

#include <optional>

#include <glm/glm.hpp>

#include "grid/hex_interpolation.h"

namespace hexray {

/// The local coordinates of p in `map`'s cell, from `hint`: a nearby
/// point's local coordinates, the point, and J⁻¹ of this same map at or
/// near it (as TrilinearMap::invert leaves it; another cell's J⁻¹ says
/// nothing of whether this one is flat). The same answer as
/// TrilinearMap::invert to its tolerance, nullopt where that fails; on
/// success the hint is moved to p, its J⁻¹ the one last used (at p or at a
/// point near it). A zero J⁻¹ (no point yet): TrilinearMap::invert itself.
/// `guess`: where the corrections start instead of the hint's tangent
/// local + J⁻¹ (p − world) (a caller that knows better, e.g. the secant
/// through the last two points of a row).
std::optional<glm::dvec3> invert_along_row(const TrilinearMap& map, const glm::dvec3& p, InversionHint& hint,
                                           const glm::dvec3* guess = nullptr);

/// J⁻¹ of `map` at `local`, or nullopt where |det J| ≤ 1e-12 · size³ (as
/// TrilinearMap::invert refuses).
std::optional<glm::dmat3> inverse_jacobian_at(const TrilinearMap& map, const glm::dvec3& local);

}  // namespace hexray

#pragma once
// Values inside a hexahedral cell from its 8 corner values (R §4). Corners are
// numbered by their offsets (di, dj, dk) as corner = di + 2·dj + 4·dk.

#include <array>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>

namespace hexray {

enum class Interpolation { nearest, trilinear, inverse_distance, isoparametric };

/// "nearest", "trilinear", "inverse_distance", "isoparametric".
std::optional<Interpolation> parse_interpolation(std::string_view name);
std::string_view to_string(Interpolation method);

using CornerWeights = std::array<double, 8>;

/// Trilinear weights at local coordinates f ∈ [0, 1]³.
CornerWeights trilinear_weights(const glm::dvec3& f);

/// R §4.2's inverse distance weights (after Barnhill and Stead):
///   wᵢ = Π_{k≠i} d_k² / Σ_j Π_{l≠j} d_l²,
/// which equals 1/dᵢ² normalised but stays defined at a corner, where that
/// corner's weight is exactly 1 and the others exactly 0.
CornerWeights inverse_distance_weights(const std::array<glm::dvec3, 8>& corners, const glm::dvec3& p);

/// Σ wᵢ vᵢ.
double weighted_sum(const CornerWeights& w, const std::array<double, 8>& values);

}  // namespace hexray

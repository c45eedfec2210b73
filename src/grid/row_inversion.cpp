#include "grid/row_inversion.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

// Corrections before TrilinearMap::invert takes over. Half the blunt fin's
// points at 160×128×128 need none (the guess is within the tolerance
// already), most others two to four, like Newton from the same guess.
constexpr int kMostCorrections = 6;
// A correction shrinking by less than this factor from the one before: the
// frozen J⁻¹ is too far from the current one, rebuild it (at 0.1 instead,
// a fifth of the blunt fin's points needed four to six corrections and 4%
// fell back to Newton; at 0.01, 0.5%).
constexpr double kSlowContraction = 0.01;

double largest(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

}  // namespace

std::optional<glm::dmat3> inverse_jacobian_at(const TrilinearMap& map, const glm::dvec3& local) {
    const double size = map.size();
    const glm::dmat3 j = map.jacobian(local);
    // Rows of J⁻¹: (J₁ × J₂, J₂ × J₀, J₀ × J₁) / det, as TrilinearMap::newton.
    const glm::dvec3 r0 = glm::cross(j[1], j[2]);
    const double det = glm::dot(j[0], r0);
    if (!(std::abs(det) > 1e-12 * size * size * size)) return std::nullopt;
    return glm::transpose(glm::dmat3(r0, glm::cross(j[2], j[0]), glm::cross(j[0], j[1]))) * (1.0 / det);
}

std::optional<glm::dvec3> invert_along_row(const TrilinearMap& map, const glm::dvec3& p, InversionHint& hint,
                                           const glm::dvec3* guess) {
    glm::dmat3 inverse = hint.inverse_jacobian;
    if (!(map.size() > 0.0) || inverse == glm::dmat3(0.0)) return map.invert(p, hint);
    const double tolerance = 1e-10 * map.size();  // TrilinearMap::invert's residual criterion
    glm::dvec3 local = guess ? *guess : hint.local + inverse * (p - hint.world);
    double last_correction = 0.0;
    for (int c = 0; c <= kMostCorrections; ++c) {
        const glm::dvec3 residual = p - map(local);
        if (glm::dot(residual, residual) <= tolerance * tolerance) {
            hint = {local, p, inverse};
            return local;
        }
        if (c == kMostCorrections) break;
        glm::dvec3 correction = inverse * residual;
        if (c > 0 && largest(correction) > kSlowContraction * last_correction) {
            const auto fresh = inverse_jacobian_at(map, local);
            if (!fresh) break;
            inverse = *fresh;
            correction = inverse * residual;
        }
        local += correction;
        last_correction = largest(correction);
        if (!std::isfinite(local.x + local.y + local.z)) break;
        // Newton's other criterion: a step below 1e-12 in local units (in
        // a cell so small that the residual is mostly rounding).
        if (glm::dot(correction, correction) <= 1e-24) {
            hint = {local, p, inverse};
            return local;
        }
    }
    return map.invert(p, hint);
}

}  // namespace hexray

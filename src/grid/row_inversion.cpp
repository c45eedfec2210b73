#include "grid/row_inversion.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// The chord method's arithmetic with x and y two at a time in one SSE2
// register and z beside them. GCC kept glm's vectors in scalars and moved
// them between registers and the stack (three moves an operation); here each
// component still gets the same products and sums in the same order as
// glm's expressions (TrilinearMap::operator(), dmat3 × dvec3, glm::dot), so
// the same bits.
struct Split {
    __m128d xy;
    double z;
};

Split split(const glm::dvec3& v) { return {_mm_loadu_pd(&v.x), v.z}; }
glm::dvec3 joined(const Split& v) {
    glm::dvec3 out;
    _mm_storeu_pd(&out.x, v.xy);
    out.z = v.z;
    return out;
}

// p − X(l): X as m0 + l.x (m1 + l.y (m4 + l.z m7) + l.z m5) + l.y (m2 + l.z m6) + l.z m3.
Split residual_at(const std::array<glm::dvec3, 8>& m, const Split& p, const Split& l) {
    const double lx = _mm_cvtsd_f64(l.xy), ly = _mm_cvtsd_f64(_mm_unpackhi_pd(l.xy, l.xy)), lz = l.z;
    const __m128d x2 = _mm_set1_pd(lx), y2 = _mm_set1_pd(ly), z2 = _mm_set1_pd(lz);
    const auto xy = [&m](std::size_t k) { return _mm_loadu_pd(&m[k].x); };
    __m128d a = _mm_add_pd(xy(1), _mm_mul_pd(y2, _mm_add_pd(xy(4), _mm_mul_pd(z2, xy(7)))));
    a = _mm_add_pd(a, _mm_mul_pd(z2, xy(5)));
    __m128d sum = _mm_add_pd(xy(0), _mm_mul_pd(x2, a));
    sum = _mm_add_pd(sum, _mm_mul_pd(y2, _mm_add_pd(xy(2), _mm_mul_pd(z2, xy(6)))));
    sum = _mm_add_pd(sum, _mm_mul_pd(z2, xy(3)));
    const double az = (m[1].z + ly * (m[4].z + lz * m[7].z)) + lz * m[5].z;
    const double sz = ((m[0].z + lx * az) + ly * (m[2].z + lz * m[6].z)) + lz * m[3].z;
    return {_mm_sub_pd(p.xy, sum), p.z - sz};
}

// (v.x² + v.y²) + v.z², as glm::dot.
double squared_length(const Split& v) {
    const __m128d sq = _mm_mul_pd(v.xy, v.xy);
    return (_mm_cvtsd_f64(sq) + _mm_cvtsd_f64(_mm_unpackhi_pd(sq, sq))) + v.z * v.z;
}

// J⁻¹ v: each component (c0 v.x + c1 v.y) + c2 v.z, as glm's dmat3 × dvec3.
Split times(const glm::dmat3& inverse, const Split& v) {
    const double vx = _mm_cvtsd_f64(v.xy), vy = _mm_cvtsd_f64(_mm_unpackhi_pd(v.xy, v.xy));
    const __m128d xy = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&inverse[0].x), _mm_set1_pd(vx)),
                                             _mm_mul_pd(_mm_loadu_pd(&inverse[1].x), _mm_set1_pd(vy))),
                                  _mm_mul_pd(_mm_loadu_pd(&inverse[2].x), _mm_set1_pd(v.z)));
    return {xy, (inverse[0].z * vx + inverse[1].z * vy) + inverse[2].z * v.z};
}
#endif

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
    const glm::dvec3 start = guess ? *guess : hint.local + inverse * (p - hint.world);
#if defined(__SSE2__)
    const Split point = split(p);
    Split local = split(start);
    const auto residual_of = [&](const Split& l) { return residual_at(map.monomials(), point, l); };
    const auto step = [](const Split& l, const Split& c) { return Split{_mm_add_pd(l.xy, c.xy), l.z + c.z}; };
    const auto accept = [&](const Split& l) {
        const glm::dvec3 found = joined(l);
        hint = {found, p, inverse};
        return std::optional<glm::dvec3>(found);
    };
#else
    glm::dvec3 local = start;
    const auto residual_of = [&](const glm::dvec3& l) { return p - map(l); };
    const auto squared_length = [](const glm::dvec3& v) { return glm::dot(v, v); };
    const auto times = [](const glm::dmat3& m, const glm::dvec3& v) { return m * v; };
    const auto step = [](const glm::dvec3& l, const glm::dvec3& c) { return l + c; };
    const auto joined = [](const glm::dvec3& v) { return v; };
    const auto accept = [&](const glm::dvec3& l) {
        hint = {l, p, inverse};
        return std::optional<glm::dvec3>(l);
    };
#endif
    double last_correction = 0.0;
    for (int c = 0; c <= kMostCorrections; ++c) {
        const auto residual = residual_of(local);
        if (squared_length(residual) <= tolerance * tolerance) return accept(local);
        if (c == kMostCorrections) break;
        auto correction = times(inverse, residual);
        if (c > 0 && largest(joined(correction)) > kSlowContraction * last_correction) {
            const auto fresh = inverse_jacobian_at(map, joined(local));
            if (!fresh) break;
            inverse = *fresh;
            correction = times(inverse, residual);
        }
        local = step(local, correction);
        last_correction = largest(joined(correction));
        const glm::dvec3 at = joined(local);
        if (!std::isfinite(at.x + at.y + at.z)) break;
        // Newton's other criterion: a step below 1e-12 in local units (in
        // a cell so small that the residual is mostly rounding).
        if (squared_length(correction) <= 1e-24) return accept(local);
    }
    return map.invert(p, hint);
}

}  // namespace hexray

#pragma once
// A trilinear polynomial along a straight stretch: a cubic in the stretch's
// fraction x ∈ [0, 1]. Both interpolants the renderer pre-integrates are
// trilinear in some coordinates — R §4's physical trilinear in (x, y, z), the
// isoparametric one in the cell's local (r, s, t) — so along a ray they are
// exact cubics in t where those coordinates move linearly with t (physical
// coordinates always; local ones where the cell is affine along the stretch).
// Four coefficients per stretch then stand for any number of values along it,
// where a Newton solve per value would be needed otherwise.

#include <array>

#include <glm/glm.hpp>

#include "grid/hex_interpolation.h"

namespace hexray {

/// c0 + c1 x + c2 x² + c3 x³.
struct SegmentCubic {
    std::array<double, 4> c{};

    double operator()(double x) const { return c[0] + x * (c[1] + x * (c[2] + x * c[3])); }
    /// Its value at both ends: c0 and the sum of the coefficients.
    double front() const { return c[0]; }
    double back() const { return c[0] + c[1] + c[2] + c[3]; }
};

/// Monomial coefficients a, b, c, d, e, f, g, h of a trilinear polynomial
/// a + b r + c s + d t + e rs + f rt + g st + h rst in R's order.
using TrilinearMonomials = std::array<double, 8>;

/// The monomials of the trilinear interpolant of 8 corner values (corner c
/// at (c & 1, c >> 1 & 1, c >> 2 & 1)), the isoparametric interpolant's.
inline TrilinearMonomials corner_monomials(const CornerValues& v) {
    return {v[0],
            v[1] - v[0],
            v[2] - v[0],
            v[4] - v[0],
            (v[3] - v[2]) - (v[1] - v[0]),
            (v[5] - v[4]) - (v[1] - v[0]),
            (v[6] - v[4]) - (v[2] - v[0]),
            ((v[7] - v[6]) - (v[5] - v[4])) - ((v[3] - v[2]) - (v[1] - v[0]))};
}

/// The polynomial along q(x) = q0 + x·dq.
SegmentCubic cubic_along(const TrilinearMonomials& m, const glm::dvec3& q0, const glm::dvec3& dq);

/// R's physical trilinear along the segment from p0 to p1: exact.
SegmentCubic cubic_along(const PhysicalTrilinear& f, const glm::dvec3& p0, const glm::dvec3& p1);

}  // namespace hexray

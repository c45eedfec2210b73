#include "grid/hex_containment.h"

#include <algorithm>
#include <array>

#include "core/exact_predicates.h"
#include "grid/hex_cell.h"

namespace hexray {
namespace {

enum class Crossing { none, through, degenerate };

// Whether the segment p→q crosses triangle abc at one interior point of both;
// `degenerate` where q lies on the triangle's plane or the segment passes
// through one of its edges or vertices (p itself on the triangle is decided
// before). The crossing's parity is then unreliable, and another q is tried.
Crossing segment_crossing(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p,
                          const glm::dvec3& q) {
    const int side_p = orientation_sign(a, b, c, p);
    const int side_q = orientation_sign(a, b, c, q);
    if (side_q == 0) return Crossing::degenerate;
    if (side_p == 0) return Crossing::none;  // p on the plane, off the triangle: the segment leaves it at once
    if (side_p == side_q) return Crossing::none;
    const int ab = orientation_sign(p, q, a, b), bc = orientation_sign(p, q, b, c), ca = orientation_sign(p, q, c, a);
    const bool any_negative = ab < 0 || bc < 0 || ca < 0, any_positive = ab > 0 || bc > 0 || ca > 0;
    if (any_negative && any_positive) return Crossing::none;
    if (ab == 0 || bc == 0 || ca == 0) return Crossing::degenerate;
    return Crossing::through;
}

// Fixed directions with no special relation to grid axes, so a segment along
// one seldom meets an edge exactly; each degenerate case moves to the next.
constexpr std::array<glm::dvec3, 6> kProbeDirections{{{0.5773, 0.6123, 0.5402},
                                                      {-0.3211, 0.8432, -0.4312},
                                                      {0.7071, -0.1234, -0.6962},
                                                      {-0.6554, -0.5231, 0.5449},
                                                      {0.1117, -0.9312, 0.3471},
                                                      {-0.8901, 0.2718, -0.3659}}};

}  // namespace

bool hex_cell_contains(const CellCorners& corners, const glm::dvec3& p) {
    glm::dvec3 lo = corners[0], hi = corners[0];
    for (const auto& c : corners) {
        lo = glm::min(lo, c);
        hi = glm::max(hi, c);
    }
    if (glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi))) return false;
    const auto& triangles = cell_corner_triangles();
    std::array<bool, 12> usable{};
    for (std::size_t t = 0; t < 12; ++t) {
        const auto& [a, b, c] = triangles[t];
        const auto &pa = corners[static_cast<std::size_t>(a)], &pb = corners[static_cast<std::size_t>(b)],
                   &pc = corners[static_cast<std::size_t>(c)];
        usable[t] = !is_zero_area_triangle(pa, pb, pc);
        if (usable[t] && orientation_sign(pa, pb, pc, p) == 0 && triangle_contains(pa, pb, pc, p)) return true;
    }
    // Any segment from p to beyond the box crosses the closed surface an odd
    // number of times exactly where p is inside.
    const double reach = 2.0 * (glm::length(hi - lo) + 1.0);
    for (const glm::dvec3& direction : kProbeDirections) {
        const glm::dvec3 q = p + reach * direction;
        int crossings = 0;
        bool degenerate = false;
        for (std::size_t t = 0; t < 12 && !degenerate; ++t) {
            if (!usable[t]) continue;
            const auto& [a, b, c] = triangles[t];
            const Crossing x = segment_crossing(corners[static_cast<std::size_t>(a)], corners[static_cast<std::size_t>(b)],
                                                corners[static_cast<std::size_t>(c)], p, q);
            degenerate = x == Crossing::degenerate;
            crossings += x == Crossing::through;
        }
        if (!degenerate) return crossings % 2 == 1;
    }
    return false;  // every probe grazed an edge: not seen in practice; "outside" is the safe answer
}

}  // namespace hexray

#pragma once
// Decisions about degenerate geometry made exactly (CGAL's filtered exact
// predicates), so no epsilon decides whether a triangle exists.

#include <glm/glm.hpp>

namespace hexray {

/// True when the three points are collinear (or coincide): a triangle with
/// exactly zero area.
bool is_zero_area_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// The sign (−1, 0 or +1) of the orientation of the tetrahedron (a, b, c, d),
/// i.e. of det[b − a, c − a, d − a]: 0 exactly where the four are coplanar.
int orientation_sign(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

/// True where p lies on the closed triangle abc, which must have non-zero
/// area (is_zero_area_triangle false).
bool triangle_contains(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p);

}  // namespace hexray

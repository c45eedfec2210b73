#pragma once
// Decisions about degenerate geometry made exactly (CGAL's filtered exact
// predicates), so no epsilon decides whether a triangle exists.

#include <glm/glm.hpp>

namespace hexray {

/// True when the three points are collinear (or coincide): a triangle with
/// exactly zero area.
bool is_zero_area_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace hexray

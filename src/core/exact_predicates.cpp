#include "core/exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace hexray {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
Kernel::Point_3 to_cgal(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
}  // namespace

bool is_zero_area_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return CGAL::collinear(to_cgal(a), to_cgal(b), to_cgal(c));
}

int orientation_sign(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    return static_cast<int>(CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c), to_cgal(d)));
}

bool triangle_contains(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p) {
    return Kernel::Triangle_3(to_cgal(a), to_cgal(b), to_cgal(c)).has_on(to_cgal(p));
}

}  // namespace hexray

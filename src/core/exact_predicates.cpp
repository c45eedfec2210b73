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

}  // namespace hexray

#include "primitives/ray_triangle.h"

#include <cmath>
#include <utility>

namespace hexray {

RayTriangleFrame::RayTriangleFrame(const Ray& ray) : origin(ray.origin), t_min(ray.t_min), t_max(ray.t_max) {
    const glm::dvec3 d = ray.direction;
    const glm::dvec3 a = glm::abs(d);
    kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0.0) std::swap(kx, ky);  // keep the winding of the projected triangle
    shear_x = d[kx] / d[kz];
    shear_y = d[ky] / d[kz];
    shear_z = 1.0 / d[kz];
}

std::optional<TriangleHit> intersect_triangle(const RayTriangleFrame& f, const glm::dvec3& a,
                                              const glm::dvec3& b, const glm::dvec3& c) {
    return intersect_projected(f, project_vertex(f, a), project_vertex(f, b), project_vertex(f, c));
}

}  // namespace hexray

#include "primitives/ray_triangle.h"

#include <cmath>
#include <utility>

namespace hexray {
namespace {

using Projected = ProjectedVertex;

// Sign of the edge function E = q.x·p.y − q.y·p.x of edge p→q at the origin,
// after moving the origin by (ε, ε²): E + ε(q.y − p.y) + ε²(p.x − q.x).
int perturbed_sign(double e, const Projected& p, const Projected& q) {
    if (e > 0.0) return 1;
    if (e < 0.0) return -1;
    if (q.y != p.y) return q.y > p.y ? 1 : -1;
    if (p.x != q.x) return p.x > q.x ? 1 : -1;
    return 0;  // the edge is a point in projection
}

}  // namespace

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

ProjectedVertex project_vertex(const RayTriangleFrame& f, const glm::dvec3& v) {
    const glm::dvec3 r = v - f.origin;
    return {r[f.kx] - f.shear_x * r[f.kz], r[f.ky] - f.shear_y * r[f.kz], f.shear_z * r[f.kz]};
}

std::optional<TriangleHit> intersect_triangle(const RayTriangleFrame& f, const glm::dvec3& a,
                                              const glm::dvec3& b, const glm::dvec3& c) {
    return intersect_projected(f, project_vertex(f, a), project_vertex(f, b), project_vertex(f, c));
}

std::optional<TriangleHit> intersect_projected(const RayTriangleFrame& f, const ProjectedVertex& A,
                                               const ProjectedVertex& B, const ProjectedVertex& C) {
    const double u = C.x * B.y - C.y * B.x;  // edge b→c
    const double v = A.x * C.y - A.y * C.x;  // edge c→a
    const double w = B.x * A.y - B.y * A.x;  // edge a→b
    const int su = perturbed_sign(u, B, C);
    const int sv = perturbed_sign(v, C, A);
    const int sw = perturbed_sign(w, A, B);
    if (su == 0 || su != sv || su != sw) return std::nullopt;

    const double det = u + v + w;
    if (det == 0.0 || (det > 0.0) != (su > 0)) return std::nullopt;  // seen edge-on
    const double t = (u * A.z + v * B.z + w * C.z) / det;
    if (!(t > f.t_min && t < f.t_max)) return std::nullopt;
    return TriangleHit{t, u / det, v / det, w / det};
}

}  // namespace hexray

#pragma once
// Watertight ray–triangle intersection (Woop, Benthin and Wald 2013; R §3.2):
// the triangle is moved into the ray's frame, where the ray is the +z axis,
// and the three 2-D edge functions are evaluated at the origin.
//
// Woop's test alone counts a ray through a shared edge or vertex in every
// triangle that touches it. Here an edge function that is exactly zero takes
// the sign it would have if the ray were moved by an infinitesimal (ε, ε²) in
// the projected plane (symbolic perturbation, the "top-left rule" of
// rasterisers), so such a ray hits exactly one of the triangles that share the
// edge or vertex — never none, never two. The shared edge's function is
// computed from the same two projected vertices in both triangles, so its
// value (and its tie-break) agree up to sign; that needs -ffp-contract=off.

#include <optional>

#include <glm/gtc/type_ptr.hpp>

#include "core/ray.h"

namespace hexray {

/// The per-ray part of the test, computed once and shared by all triangles.
struct RayTriangleFrame {
    glm::dvec3 origin{0.0};
    int kx = 0, ky = 1, kz = 2;   // axes permuted so the ray's largest component is z
    double shear_x = 0.0, shear_y = 0.0, shear_z = 1.0;
    double t_min = 0.0, t_max = 0.0;

    explicit RayTriangleFrame(const Ray& ray);
};

struct TriangleHit {
    double t = 0.0;
    double b0 = 0.0, b1 = 0.0, b2 = 0.0;  // barycentric weights of a, b, c
};

/// A vertex moved into the ray's frame (the ray is the +z axis there).
struct ProjectedVertex {
    double x = 0.0, y = 0.0, z = 0.0;
};
/// Inline, like intersect_projected: a curvilinear walk calls both for every
/// cell a ray crosses.
/// The axes are picked through pointers, not glm's operator[] (a switch on
/// the index, three compare-and-branch chains a vertex); (v − o)[k] is
/// v[k] − o[k], so the same numbers.
inline ProjectedVertex project_vertex(const RayTriangleFrame& f, const glm::dvec3& v) {
    const double* p = glm::value_ptr(v);
    const double* o = glm::value_ptr(f.origin);
    const double rx = p[f.kx] - o[f.kx], ry = p[f.ky] - o[f.ky], rz = p[f.kz] - o[f.kz];
    return {rx - f.shear_x * rz, ry - f.shear_y * rz, f.shear_z * rz};
}

namespace detail {
// Sign of the edge function E = q.x·p.y − q.y·p.x of edge p→q at the origin,
// after moving the origin by (ε, ε²): E + ε(q.y − p.y) + ε²(p.x − q.x).
// Branch-free where E ≠ 0, which is nearly always.
inline int perturbed_sign(double e, const ProjectedVertex& p, const ProjectedVertex& q) {
    const int s = static_cast<int>(e > 0.0) - static_cast<int>(e < 0.0);
    if (s != 0 || e != 0.0) return s;  // e is NaN: 0, never a hit
    if (q.y != p.y) return q.y > p.y ? 1 : -1;
    if (p.x != q.x) return p.x > q.x ? 1 : -1;
    return 0;  // the edge is a point in projection
}
}  // namespace detail

/// An edge function of the test and its perturbed sign (never 0 unless the
/// edge is a point in projection).
struct EdgeFunction {
    double value;
    int sign;
};

/// The edge function's value alone, for callers that take the signs of
/// many at once (and perturbed_sign only where a value is zero).
inline double edge_value(const ProjectedVertex& p, const ProjectedVertex& q) { return q.x * p.y - q.y * p.x; }

/// The edge function of edge p→q. Reversing the edge negates both exactly,
/// so a shape can evaluate each shared edge once, in a fixed direction.
inline EdgeFunction edge_function(const ProjectedVertex& p, const ProjectedVertex& q) {
    const double e = edge_value(p, q);
    return {e, detail::perturbed_sign(e, p, q)};
}

/// The rest of the test for triangle (A, B, C) once its edge functions u
/// (b→c), v (c→a) and w (a→b) are known to share the non-zero sign `sign`.
inline std::optional<TriangleHit> hit_from_edges(const RayTriangleFrame& f, const ProjectedVertex& A,
                                                 const ProjectedVertex& B, const ProjectedVertex& C, double u,
                                                 double v, double w, int sign) {
    const double det = u + v + w;
    if (det == 0.0 || (det > 0.0) != (sign > 0)) return std::nullopt;  // seen edge-on
    const double t = (u * A.z + v * B.z + w * C.z) / det;
    if (!(t > f.t_min && t < f.t_max)) return std::nullopt;
    return TriangleHit{t, u / det, v / det, w / det};
}

/// The test on vertices already projected, for shapes whose triangles share
/// vertices (a cell's 8 corners serve its 12 triangles). Watertight as long
/// as a shared vertex is projected once, or identically each time.
inline std::optional<TriangleHit> intersect_projected(const RayTriangleFrame& f, const ProjectedVertex& A,
                                                      const ProjectedVertex& B, const ProjectedVertex& C) {
    const EdgeFunction u = edge_function(B, C), v = edge_function(C, A), w = edge_function(A, B);
    if (u.sign == 0 || u.sign != v.sign || u.sign != w.sign) return std::nullopt;
    return hit_from_edges(f, A, B, C, u.value, v.value, w.value, u.sign);
}

/// The hit of the frame's ray with triangle (a, b, c), if t lies in (t_min, t_max).
/// A triangle seen edge-on, or one that is degenerate in the ray's projection,
/// is never hit.
std::optional<TriangleHit> intersect_triangle(const RayTriangleFrame& frame, const glm::dvec3& a,
                                              const glm::dvec3& b, const glm::dvec3& c);

}  // namespace hexray

#include "grid/segment_cubic.h"

namespace hexray {

SegmentCubic cubic_along(const TrilinearMonomials& m, const glm::dvec3& q0, const glm::dvec3& dq) {
    const double r = q0.x, s = q0.y, t = q0.z, dr = dq.x, ds = dq.y, dt = dq.z;
    SegmentCubic out;
    auto& c = out.c;
    // a + b r + c s + d t
    c[0] = m[0] + m[1] * r + m[2] * s + m[3] * t;
    c[1] = m[1] * dr + m[2] * ds + m[3] * dt;
    // e rs + f rt + g st
    c[0] += m[4] * r * s + m[5] * r * t + m[6] * s * t;
    c[1] += m[4] * (r * ds + s * dr) + m[5] * (r * dt + t * dr) + m[6] * (s * dt + t * ds);
    c[2] = m[4] * dr * ds + m[5] * dr * dt + m[6] * ds * dt;
    // h rst
    c[0] += m[7] * r * s * t;
    c[1] += m[7] * (dr * s * t + r * ds * t + r * s * dt);
    c[2] += m[7] * (dr * ds * t + dr * s * dt + r * ds * dt);
    c[3] = m[7] * dr * ds * dt;
    return out;
}

SegmentCubic cubic_along(const PhysicalTrilinear& f, const glm::dvec3& p0, const glm::dvec3& p1) {
    const glm::dvec3 q0 = f.scaled(p0);
    return cubic_along(f.coefficients(), q0, f.scaled(p1) - q0);
}

}  // namespace hexray

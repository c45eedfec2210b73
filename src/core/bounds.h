#pragma once
// An axis-aligned box in world space: what an object occupies, for framing
// a camera on a scene (core/camera_framing.h).

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace hexray {

struct Bounds {
    glm::dvec3 min{std::numeric_limits<double>::infinity()};
    glm::dvec3 max{-std::numeric_limits<double>::infinity()};

    /// True until a point is added.
    bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
    /// Grows to hold `p`; non-finite points are left out.
    void add(const glm::dvec3& p) {
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return;
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void add(const Bounds& b) {
        if (b.empty()) return;
        add(b.min);
        add(b.max);
    }
    glm::dvec3 center() const { return 0.5 * (min + max); }
    /// The radius of the bounding sphere about center(): half the diagonal.
    double radius() const { return 0.5 * glm::length(max - min); }
};

}  // namespace hexray

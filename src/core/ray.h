#pragma once
#include <glm/glm.hpp>
#include <limits>

namespace hexray {

/// A ray o + t·d; only t in (t_min, t_max) counts. `direction` need not be unit
/// length, but camera rays are.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    double t_min = 0.0;
    double t_max = std::numeric_limits<double>::infinity();

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

}  // namespace hexray

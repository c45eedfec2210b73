#pragma once
// The scattered points a splat distributes: where each lies, its value, and
// (for --adaptive-radius) its own filter radius. Order matters: it is the
// "input order" that breaks the Z-buffer's ties and fixes the order of the
// A-buffer's sums, so every output is the same for any thread count.

#include <vector>

#include <glm/glm.hpp>

namespace hexray {

struct SplatPoints {
    std::vector<glm::dvec3> positions;
    std::vector<float> values;
    /// One radius per point, or empty: every point takes the splat's radius.
    std::vector<double> radii;

    std::size_t size() const { return positions.size(); }
};

}  // namespace hexray

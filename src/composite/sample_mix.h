#pragma once
// What every volume open at one sample position contributes, mixed so the
// result does not depend on the order the volumes were asked in: the media
// combine as one (opacities as 1 − Π(1 − αᵢ), colours weighted by opacity),
// and isosurface crossings found in front of the sample composite first, in
// depth order.

#include <vector>

#include "composite/pixel.h"

namespace hexray {

class SampleMix {
public:
    void clear();
    /// A medium sample: premultiplied colour and its opacity.
    void add_medium(const glm::dvec3& premultiplied, double alpha);
    /// A surface crossing at depth t in front of the sample: colour and opacity.
    void add_surface(double t, const glm::dvec3& color, double alpha);

    /// Composites the surfaces (nearest first), then the mixed medium.
    void composite_into(Pixel& pixel);

    struct Surface {
        double t;
        glm::dvec3 color;
        double alpha;
    };
    /// The surfaces added since the last clear, in the order added.
    const std::vector<Surface>& surfaces() const { return surfaces_; }
    /// The mixed medium's opacity so far.
    double medium_alpha() const { return media_ == 1 ? alpha_sum_ : 1.0 - transparency_; }

private:
    std::vector<Surface> surfaces_;
    glm::dvec3 color_sum_{0.0};
    double alpha_sum_ = 0.0;
    double transparency_ = 1.0;
    int media_ = 0;
};

}  // namespace hexray

#pragma once
// The pixel of R §3: it composites itself front to back. Colours are
// premultiplied by opacity; "over" with the pixel in front:
//   C += (1 - A) · c,   A += (1 - A) · a.
// Once A reaches the opacity threshold the pixel counts as opaque and the ray
// may stop (early ray termination).

#include <glm/glm.hpp>

namespace hexray {

class Pixel {
public:
    explicit Pixel(double opacity_threshold = 0.99) : threshold_(opacity_threshold) {}

    /// Puts a premultiplied contribution (colour already scaled by `alpha`)
    /// behind what the pixel holds.
    void composite_premultiplied(const glm::dvec3& color, double alpha) {
        const double remaining = 1.0 - alpha_;
        color_ += remaining * color;
        alpha_ += remaining * alpha;
    }
    /// Puts a surface of colour `color` and opacity `alpha` behind what the pixel holds.
    void composite(const glm::dvec3& color, double alpha) { composite_premultiplied(color * alpha, alpha); }

    bool is_opaque() const { return alpha_ >= threshold_; }
    const glm::dvec3& color() const { return color_; }  // premultiplied
    double alpha() const { return alpha_; }
    double threshold() const { return threshold_; }

private:
    glm::dvec3 color_{0.0};
    double alpha_ = 0.0;
    double threshold_;
};

}  // namespace hexray

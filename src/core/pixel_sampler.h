#pragma once
// Where the samples of a pixel lie: its centre for one sample; otherwise
// Kensler's correlated multi-jittered pattern (Pixar tech memo 13-01, 2013),
// stratified in x, in y and jointly for any count, and deterministic: the
// pattern of a pixel depends only on the pixel and the sample count.

#include <cstdint>

#include <glm/glm.hpp>

namespace hexray {

class PixelSampler {
public:
    explicit PixelSampler(int samples_per_pixel);

    int count() const { return count_; }
    /// Offset in [0, 1)² of sample `s` of pixel (x, y) from its top-left corner.
    glm::dvec2 offset(int s, int x, int y) const;

private:
    int count_;
    int columns_;
    int rows_;
};

}  // namespace hexray

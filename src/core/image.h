#pragma once
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

/// A float RGBA image, row 0 at the top, stored row by row. A rendered
/// frame holds premultiplied colour and the objects' own alpha, so partial
/// frames composite by depth; add_background makes it the picture seen.
class Image {
public:
    Image() = default;
    Image(int width, int height) : width_(width), height_(height),
        pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::vec4(0.0f)) {}

    int width() const { return width_; }
    int height() const { return height_; }
    glm::vec4& at(int x, int y) { return pixels_[index(x, y)]; }
    const glm::vec4& at(int x, int y) const { return pixels_[index(x, y)]; }
    /// Interleaved RGBA floats, as OpenImageIO reads and writes them.
    const float* data() const { return &pixels_.front().x; }
    float* data() { return &pixels_.front().x; }

private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
    }
    int width_ = 0;
    int height_ = 0;
    std::vector<glm::vec4> pixels_;
};

/// Puts the opaque `background` behind every pixel of a premultiplied frame:
/// RGB += (1 − A) · background, A = 1 — the picture seen, opaque everywhere
/// (as ParaView saves a screenshot). A frame left without it keeps the
/// objects' own alpha: a transparent background.
inline void add_background(Image& image, const glm::dvec3& background) {
    const glm::vec3 b(background);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            glm::vec4& p = image.at(x, y);
            p = glm::vec4(glm::vec3(p) + (1.0f - p.w) * b, 1.0f);
        }
}

}  // namespace hexray

#pragma once
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

/// A float RGBA image, row 0 at the top, stored row by row.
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

}  // namespace hexray

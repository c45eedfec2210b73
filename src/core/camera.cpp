#include "core/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexray {

Camera::Camera(const CameraSettings& settings, int width, int height)
    : settings_(settings), width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
    const glm::dvec3 view = settings.look_at - settings.eye;
    if (glm::length(view) == 0.0) throw std::invalid_argument("eye and look_at are the same point");
    forward_ = glm::normalize(view);
    const glm::dvec3 side = glm::cross(forward_, settings.up);
    if (glm::length(side) < 1e-12 * glm::length(settings.up) || glm::length(settings.up) == 0.0)
        throw std::invalid_argument("up is zero or parallel to the view direction");
    right_ = glm::normalize(side);
    up_ = glm::cross(right_, forward_);

    if (settings.projection == Projection::perspective) {
        if (!(settings.fov_degrees > 0.0 && settings.fov_degrees < 180.0))
            throw std::invalid_argument("fov must lie strictly between 0 and 180 degrees");
        half_height_ = std::tan(0.5 * settings.fov_degrees * std::numbers::pi / 180.0);
    } else {
        if (!(settings.view_height > 0.0 && std::isfinite(settings.view_height)))
            throw std::invalid_argument("view_height must be positive");
        half_height_ = 0.5 * settings.view_height;
    }
    half_width_ = half_height_ * static_cast<double>(width) / static_cast<double>(height);
}

Ray Camera::ray_through(double px, double py) const {
    const double sx = (2.0 * px / width_ - 1.0) * half_width_;
    const double sy = (1.0 - 2.0 * py / height_) * half_height_;
    Ray ray;
    if (settings_.projection == Projection::perspective) {
        ray.origin = settings_.eye;
        ray.direction = glm::normalize(forward_ + sx * right_ + sy * up_);
    } else {
        ray.origin = settings_.eye + sx * right_ + sy * up_;
        ray.direction = forward_;
    }
    return ray;
}

ViewPoint Camera::to_view(const glm::dvec3& p) const {
    const glm::dvec3 d = p - settings_.eye;
    return {glm::dot(d, right_), glm::dot(d, up_), glm::dot(d, forward_)};
}

ScreenPoint Camera::to_screen(const ViewPoint& v) const {
    double sx = v.x, sy = v.y;
    if (perspective()) {
        sx /= v.depth;
        sy /= v.depth;
    }
    ScreenPoint s;
    s.x = (sx / half_width_ + 1.0) * 0.5 * width_;
    s.y = (1.0 - sy / half_height_) * 0.5 * height_;
    s.depth = v.depth;
    return s;
}

std::optional<ScreenPoint> Camera::project(const glm::dvec3& p) const {
    const ViewPoint v = to_view(p);
    if (perspective() && !(v.depth > 0.0)) return std::nullopt;
    return to_screen(v);
}

}  // namespace hexray

#pragma once
// The camera maps continuous pixel coordinates to rays and world points back to
// pixel coordinates. Pixel (x, y) covers [x, x+1) × [y, y+1); row 0 is the top.

#include <optional>

#include "core/ray.h"

namespace hexray {

enum class Projection { perspective, orthographic };

struct CameraSettings {
    Projection projection = Projection::perspective;
    glm::dvec3 eye{0.0, 0.0, 10.0};
    glm::dvec3 look_at{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov_degrees = 30.0;   // perspective: vertical field of view
    double view_height = 10.0;   // orthographic: world units from bottom to top
};

/// Where a world point lands on the screen: continuous pixel coordinates and
/// the distance along the view direction (positive in front of the eye).
struct ScreenPoint {
    double x = 0.0;
    double y = 0.0;
    double depth = 0.0;
};

/// A point in the camera's own frame, world units: across the screen (x
/// right, y up) and along the view direction (depth, positive in front).
struct ViewPoint {
    double x = 0.0;
    double y = 0.0;
    double depth = 0.0;
};

class Camera {
public:
    /// Throws std::invalid_argument when the settings describe no camera
    /// (eye on look_at, up parallel to the view, fov outside (0, 180), ...).
    Camera(const CameraSettings& settings, int width, int height);

    /// The ray through continuous pixel coordinates (px, py).
    Ray ray_through(double px, double py) const;

    /// Projects a world point to the screen. For a perspective camera, points
    /// at or behind the eye plane have no screen position: std::nullopt.
    std::optional<ScreenPoint> project(const glm::dvec3& p) const;
    /// The point in the camera's frame (defined everywhere).
    ViewPoint to_view(const glm::dvec3& p) const;
    /// Screen position of a point in the camera's frame; perspective: only
    /// for depth > 0. project(p) is to_screen(to_view(p)) there.
    ScreenPoint to_screen(const ViewPoint& v) const;
    bool perspective() const { return settings_.projection == Projection::perspective; }

    const CameraSettings& settings() const { return settings_; }
    int width() const { return width_; }
    int height() const { return height_; }
    const glm::dvec3& forward() const { return forward_; }
    const glm::dvec3& right() const { return right_; }
    const glm::dvec3& up() const { return up_; }

private:
    CameraSettings settings_;
    int width_;
    int height_;
    glm::dvec3 forward_, right_, up_;
    double half_height_;  // perspective: tan(fov/2); orthographic: view_height/2
    double half_width_;
};

}  // namespace hexray

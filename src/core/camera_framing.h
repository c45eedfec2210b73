#pragma once
// A camera that frames a scene's bounds, as ParaView's "Reset Camera" does:
// it looks at the centre of the bounds from a chosen direction, at the
// distance that just fits the bounding sphere in the field of view (for an
// orthographic camera: the view height that fits it), so the whole scene is
// in view whatever its size or place.
//
// The sphere is fitted into a region of the image, not the whole of it, so a
// colour legend beside the picture does not cover the data: the eye is moved
// sideways until the sphere's margins to the region's edges are equal.

#include <optional>
#include <string>
#include <string_view>

#include "core/bounds.h"
#include "core/camera.h"

namespace hexray {

/// A view direction and its up vector, as ParaView's "Set view direction"
/// buttons name them: "+x" looks along +x (from the −x side), ... "-z"
/// looks along −z (from +z: ParaView's default view); "iso" looks along
/// (−1, −1, −1), from the (+, +, +) corner. Up is +z for the x and y views
/// (as in ParaView) and +y for the z views and "iso".
struct NamedView {
    glm::dvec3 direction;
    glm::dvec3 up;
};

/// The view `name` names; nullopt for an unknown name.
std::optional<NamedView> named_view(std::string_view name);
/// The names named_view knows, for messages: "\"iso\", \"+x\", ...".
std::string named_view_choices();
/// The view a scene without a camera gets.
inline constexpr std::string_view kDefaultView = "iso";

struct CameraFraming {
    std::string view{kDefaultView};
    double azimuth = 0.0;    // degrees, the eye turned about the view's up axis through the centre (right-handed)
    double elevation = 0.0;  // degrees, the eye raised towards up (up turns with it)
    double zoom = 1.0;       // > 1 comes closer (a perspective camera's distance, an orthographic view height, / zoom)
};

/// Pixels [x0, x1) × [y0, y1) of a width × height image, row 0 at the top.
struct ScreenRegion {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// Camera settings that frame `bounds` in `region` of a width × height
/// image, with the projection, fov of `lens` (its eye, look_at and up are
/// replaced). An empty box gives `lens` back; a box of one point is framed
/// as a sphere of radius 1. Throws std::invalid_argument for an unknown
/// view, a zoom that is not positive, or an empty region.
CameraSettings frame_bounds(const Bounds& bounds, const CameraFraming& framing, const CameraSettings& lens,
                            int width, int height, const ScreenRegion& region);

}  // namespace hexray

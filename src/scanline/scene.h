#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "composite/integration.h"
#include "core/camera.h"
#include "core/camera_framing.h"
#include "core/error.h"
#include "core/light.h"
#include "primitives/renderable.h"

namespace hexray {

/// The largest image side, pixels (scene keys and command-line options).
inline constexpr int kMaxImageSide = 32768;

struct ImageSettings {
    int width = 512;
    int height = 512;
    int samples_per_pixel = 1;
    glm::dvec3 background{0.0};
    // false: the picture is opaque, the background behind every pixel;
    // true: the frame's own alpha is kept and the background left out
    // (ParaView's "Transparent Background").
    bool transparent_background = false;
    bool legend = false;       // draw the first volume's colour bar (M §6)
    std::string legend_title;  // empty: the name of the field the colours show
    std::string legend_position = "right";  // "right", "left", "top", "bottom" (io/legend.h)
    double legend_size = 0.5;  // the bar's length, a fraction of the image side it runs along
};

/// A colour legend an object asks for with a `legend` key of its own (a
/// grid surface coloured by a field): the colours of the renderable at
/// `object` in Scene::objects, on a panel of its own beside [image]'s.
struct ObjectLegend {
    std::size_t object = 0;
    std::string title;               // empty: the name of the field the colours show
    std::string position = "left";   // as ImageSettings::legend_position; one legend a side
    double size = 0.5;
    SourceLocation where;            // the object's `legend` key, for messages
};

struct RenderSettings {
    double opacity_threshold = 0.99;  // a ray stops once its pixel is this opaque
    double step = 0.0;                // volume sample spacing; 0: the smallest any volume asks for
    double step_scale = 1.0;          // multiplies every step, the volumes' own included (bench/ sweeps it)
    // Image-space adaptive refinement (scanline/adaptive_refinement.h): the
    // largest difference in any channel for a block to be interpolated; 0
    // traces every pixel. About 2.5 levels of an 8-bit image by default.
    double adaptive_tolerance = 0.01;
    bool refines() const { return adaptive_tolerance > 0.0; }  // false: every pixel traced
    // Every volume's, unless the volume names its own (composite/integration.h).
    Integration integration = kDefaultIntegration;
};

/// Everything a frame needs, as a scene file describes it.
struct Scene {
    std::filesystem::path source;  // the scene file, for messages
    ImageSettings image;
    CameraSettings camera;
    // Set where the scene file gives no eye: `hexray render` frames the
    // camera on the scene's bounds (core/camera_framing.h), `camera` giving
    // only the projection and fov. render_frame uses `camera` as it is.
    std::optional<CameraFraming> framing;
    RenderSettings render;
    std::vector<Light> lights;
    bool default_lights = false;  // no [[light]]: a headlight along the view, aimed once the camera is set
    std::vector<std::unique_ptr<Renderable>> objects;
    std::vector<ObjectLegend> object_legends;  // besides [image]'s legend of the first volume
    std::vector<std::string> warnings;  // what loading found worth saying (a constant derived field, ...)
};

/// A scene without any [[light]] (`light = []` asks for none): a headlight
/// along the view and a little ambient light, so its shapes still show.
inline std::vector<Light> default_lights(const CameraSettings& camera) {
    Light head;
    head.type = Light::Type::directional;
    head.direction = camera.look_at - camera.eye;
    head.intensity = 0.85;
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 0.15;
    return {head, ambient};
}

}  // namespace hexray

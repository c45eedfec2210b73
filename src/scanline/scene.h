#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "composite/integration.h"
#include "core/camera.h"
#include "core/light.h"
#include "primitives/renderable.h"

namespace hexray {

struct ImageSettings {
    int width = 512;
    int height = 512;
    int samples_per_pixel = 1;
    glm::dvec3 background{0.0};
    bool legend = false;       // draw the first volume's colour bar (M §6)
    std::string legend_title;
};

struct RenderSettings {
    double opacity_threshold = 0.99;  // a ray stops once its pixel is this opaque
    double step = 0.0;                // volume sample spacing; 0: the smallest any volume asks for
    double step_scale = 1.0;          // multiplies every step, the volumes' own included (bench/ sweeps it)
    // Image-space adaptive refinement (scanline/adaptive_refinement.h): the
    // largest difference in any channel for a block to be interpolated; 0
    // traces every pixel. About 2.5 levels of an 8-bit image by default.
    double adaptive_tolerance = 0.01;
    // Every volume's, unless the volume names its own (composite/integration.h).
    Integration integration = kDefaultIntegration;
};

/// Everything a frame needs, as a scene file describes it.
struct Scene {
    std::filesystem::path source;  // the scene file, for messages
    ImageSettings image;
    CameraSettings camera;
    RenderSettings render;
    std::vector<Light> lights;
    std::vector<std::unique_ptr<Renderable>> objects;
    std::vector<std::string> warnings;  // what loading found worth saying (a constant derived field, ...)
};

}  // namespace hexray

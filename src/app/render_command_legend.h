#pragma once
// The colour legends `hexray render` draws (M §6) and the framed camera that
// leaves them room: [image]'s legend of the first volume's colours, and one
// for each object that asks with a `legend` key of its own (a field-coloured
// grid surface), each on its own side; their options; and ParaView's Reset
// Camera fitted into what their panels leave free. One home for all, so what
// the render command draws and what the shipped-scene tests check (no panel
// covers data) cannot drift apart.

#include <vector>

#include "io/legend.h"
#include "scanline/scene.h"

namespace hexray {

/// One legend to draw: the colour map it shows and its options.
struct SceneLegend {
    const TransferFunction* transfer = nullptr;
    LegendOptions options;
};

/// Every legend of the scene, [image]'s first; none where nothing asks. A
/// bar along the top or bottom is shortened where its panel would meet one
/// along the left or right.
std::vector<SceneLegend> scene_legends(const Scene& scene);

/// Where each legend's panel lies in the scene's image, in scene_legends' order.
std::vector<LegendLayout> scene_legend_layouts(const Scene& scene);

/// Draws every legend into the finished picture.
void draw_scene_legends(Image& image, const Scene& scene);

/// Without an eye in the scene file, places the camera so it frames every
/// object's bounds in the part of the image the legends leave free
/// (ParaView's Reset Camera), and aims the default headlight along it.
/// A camera the scene placed by hand is left as it is.
void frame_camera(Scene& scene);

}  // namespace hexray

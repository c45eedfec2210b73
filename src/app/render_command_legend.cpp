#include "app/render_command_legend.h"

#include "core/camera_framing.h"

namespace hexray {

const VolumeStyle* legend_style(const Scene& scene) {
    if (!scene.image.legend) return nullptr;
    for (const auto& object : scene.objects)
        if (const auto* volume = dynamic_cast<const VolumePrimitive*>(object.get())) return &volume->style();
    return nullptr;
}

LegendOptions legend_options(const Scene& scene, const VolumeStyle& style) {
    LegendOptions options;
    options.title = scene.image.legend_title.empty() ? style.colors_field : scene.image.legend_title;
    options.position = parse_legend_position(scene.image.legend_position).value_or(LegendPosition::right);
    options.size = scene.image.legend_size;
    options.background = scene.image.background;
    return options;
}

std::optional<LegendLayout> scene_legend_layout(const Scene& scene) {
    const VolumeStyle* style = legend_style(scene);
    if (!style) return std::nullopt;
    return legend_layout(scene.image.width, scene.image.height, legend_options(scene, *style),
                         style->transfer);
}

void frame_camera(Scene& scene) {
    if (!scene.framing) return;
    Bounds bounds;
    for (const auto& object : scene.objects) bounds.add(object->world_bounds());
    const int w = scene.image.width, h = scene.image.height;
    ScreenRegion region{0.0, 0.0, double(w), double(h)};
    if (const auto layout = scene_legend_layout(scene)) region = legend_free_region(*layout, w, h);
    scene.camera = frame_bounds(bounds, *scene.framing, scene.camera, w, h, region);
    if (scene.default_lights) scene.lights = default_lights(scene.camera);
}

}  // namespace hexray

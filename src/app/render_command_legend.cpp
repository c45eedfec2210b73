#include "app/render_command_legend.h"

#include <algorithm>

#include "core/camera_framing.h"
#include "primitives/grid_surface.h"
#include "primitives/volume_primitive.h"

namespace hexray {
namespace {

const VolumeStyle* first_volume_style(const Scene& scene) {
    for (const auto& object : scene.objects)
        if (const auto* volume = dynamic_cast<const VolumePrimitive*>(object.get())) return &volume->style();
    return nullptr;
}

LegendOptions options_for(const Scene& scene, const std::string& title, const std::string& field,
                          const std::string& position, double size) {
    LegendOptions options;
    options.title = title.empty() ? field : title;
    options.position = parse_legend_position(position).value_or(LegendPosition::right);
    options.size = size;
    options.background = scene.image.background;
    return options;
}

bool runs_up(const LegendOptions& options) {
    return options.position == LegendPosition::right || options.position == LegendPosition::left;
}

bool apart(const PixelRect& a, const PixelRect& b, int margin) {
    return a.right() + margin <= b.x || b.right() + margin <= a.x || a.bottom() + margin <= b.y ||
           b.bottom() + margin <= a.y;
}

// Each legend has a side of its own, so only a bar along the top or bottom
// can meet one along the left or right (at a corner): where it does, its
// panel moves to the middle of the room between theirs and shortens until
// it clears them.
void clear_side_panels(std::vector<SceneLegend>& legends, int w, int h) {
    std::vector<LegendLayout> sides;
    double room_x0 = 0.0, room_x1 = w;
    for (const SceneLegend& l : legends) {
        if (!runs_up(l.options)) continue;
        sides.push_back(legend_layout(w, h, l.options, *l.transfer));
        const ScreenRegion free = legend_free_region(sides.back(), w, h);
        room_x0 = std::max(room_x0, free.x0);
        room_x1 = std::min(room_x1, free.x1);
    }
    for (SceneLegend& l : legends) {
        if (runs_up(l.options)) continue;
        const auto clear = [&] {
            const LegendLayout layout = legend_layout(w, h, l.options, *l.transfer);
            return std::all_of(sides.begin(), sides.end(), [&](const LegendLayout& side) {
                return apart(layout.panel, side.panel, std::max(layout.margin, side.margin));
            });
        };
        if (clear()) continue;
        l.options.centre = 0.5 * (room_x0 + room_x1) / w;
        for (int shortened = 0; shortened < 16 && !clear(); ++shortened) l.options.size *= 0.9;
    }
}

}  // namespace

std::vector<SceneLegend> scene_legends(const Scene& scene) {
    std::vector<SceneLegend> legends;
    if (scene.image.legend)
        if (const VolumeStyle* style = first_volume_style(scene))
            legends.push_back({&style->transfer, options_for(scene, scene.image.legend_title, style->colors_field,
                                                             scene.image.legend_position, scene.image.legend_size)});
    for (const ObjectLegend& asked : scene.object_legends) {
        const auto* surface = asked.object < scene.objects.size()
                                  ? dynamic_cast<const GridSurface*>(scene.objects[asked.object].get())
                                  : nullptr;
        if (!surface || !surface->colours()) continue;  // the reader lets only field-coloured surfaces ask
        legends.push_back({&surface->colours()->transfer,
                           options_for(scene, asked.title, surface->colours()->field, asked.position, asked.size)});
    }
    clear_side_panels(legends, scene.image.width, scene.image.height);
    return legends;
}

std::vector<LegendLayout> scene_legend_layouts(const Scene& scene) {
    std::vector<LegendLayout> layouts;
    for (const SceneLegend& legend : scene_legends(scene))
        layouts.push_back(legend_layout(scene.image.width, scene.image.height, legend.options, *legend.transfer));
    return layouts;
}

void draw_scene_legends(Image& image, const Scene& scene) {
    for (const SceneLegend& legend : scene_legends(scene)) draw_legend(image, *legend.transfer, legend.options);
}

void frame_camera(Scene& scene) {
    if (!scene.framing) return;
    Bounds bounds;
    for (const auto& object : scene.objects) bounds.add(object->world_bounds());
    const int w = scene.image.width, h = scene.image.height;
    // What every panel leaves free: each lies along its own side.
    ScreenRegion region{0.0, 0.0, double(w), double(h)};
    for (const LegendLayout& layout : scene_legend_layouts(scene)) {
        const ScreenRegion free = legend_free_region(layout, w, h);
        region = {std::max(region.x0, free.x0), std::max(region.y0, free.y0), std::min(region.x1, free.x1),
                  std::min(region.y1, free.y1)};
    }
    scene.camera = frame_bounds(bounds, *scene.framing, scene.camera, w, h, region);
    if (scene.default_lights) scene.lights = default_lights(scene.camera);
}

}  // namespace hexray

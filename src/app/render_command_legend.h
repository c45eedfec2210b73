#pragma once
// The colour legend `hexray render` draws (M §6) and the framed camera that
// leaves it room: which volume's colours it shows, its options from the
// scene's [image] table, and ParaView's Reset Camera fitted beside its
// panel. One home for both, so what the render command draws and what the
// shipped-scene tests check (the panel covers no data) cannot drift apart.

#include <optional>

#include "io/legend.h"
#include "primitives/volume_primitive.h"
#include "scanline/scene.h"

namespace hexray {

/// The first volume's style, whose colour map the legend shows; nullptr when
/// the scene asks for no legend or has no volume.
const VolumeStyle* legend_style(const Scene& scene);

/// The legend's options from the scene's [image] keys; its title defaults to
/// the field the colours show.
LegendOptions legend_options(const Scene& scene, const VolumeStyle& style);

/// Where the legend's panel lies in the scene's image; nullopt without a legend.
std::optional<LegendLayout> scene_legend_layout(const Scene& scene);

/// Without an eye in the scene file, places the camera so it frames every
/// object's bounds in the part of the image the legend leaves free
/// (ParaView's Reset Camera), and aims the default headlight along it.
/// A camera the scene placed by hand is left as it is.
void frame_camera(Scene& scene);

}  // namespace hexray

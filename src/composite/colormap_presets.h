#pragma once
// Built-in colour maps, as ParaView ships presets: control points on [0, 1]
// (sRGB display colours, as published), stretched over a range when used.
// `hexray render --list-presets` prints their names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "composite/transfer_function.h"
#include "core/srgb.h"  // srgb_to_linear(double)

namespace hexray {

struct ColormapPreset {
    std::string_view name;
    std::string_view source;  // where the control points come from
    std::vector<ColorPoint> points;  // on [0, 1]
    // The colours are sRGB display values, interpolated as displayed (as
    // ParaView and matplotlib do); "paper" is hexray's own, in linear colour.
    bool srgb = true;
};

/// Every built-in preset, "paper" first (R's, hexray's default).
const std::vector<ColormapPreset>& colormap_presets();
/// The preset called `name`; nullopt for an unknown name.
const ColormapPreset* find_colormap_preset(std::string_view name);
/// The names, for messages: "\"paper\", \"viridis\", ...".
std::string colormap_preset_choices();

/// sRGB-encoded display colour to the linear colour the renderer works in
/// (core/srgb.h, channel by channel), so a written sRGB image shows the
/// published colour.
glm::dvec3 srgb_to_linear(const glm::dvec3& encoded);

/// `points` (any range, e.g. ParaView's RGBPoints) stretched from their
/// first and last value onto [lo, hi], as ParaView applies a preset to data.
/// With `decode_srgb` the colours are sRGB display values: each piece is cut
/// into parts (some 64 parts in all) interpolated in sRGB, as the map is
/// displayed, and decoded to linear, so the renderer's linear pieces follow
/// the displayed map. A single point becomes a constant over [lo, hi].
std::vector<ColorPoint> stretch_colors(const std::vector<ColorPoint>& points, double lo, double hi, bool decode_srgb);

}  // namespace hexray

#pragma once
// Built-in colour maps, as ParaView ships presets: control points on [0, 1]
// (sRGB display colours, as published), stretched over a range when used.
// `hexray render --list-presets` prints their names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "composite/transfer_function.h"

namespace hexray {

struct ColormapPreset {
    std::string_view name;
    std::string_view source;  // where the control points come from
    std::vector<ColorPoint> points;  // on [0, 1], sRGB-encoded colours
};

/// Every built-in preset, "paper" first (R's, hexray's default).
const std::vector<ColormapPreset>& colormap_presets();
/// The preset called `name`; nullopt for an unknown name.
const ColormapPreset* find_colormap_preset(std::string_view name);
/// The names, for messages: "\"paper\", \"viridis\", ...".
std::string colormap_preset_choices();

/// sRGB-encoded display colour to the linear colour the renderer works in
/// (IEC 61966-2-1), so a written sRGB image shows the published colour.
double srgb_to_linear(double encoded);
glm::dvec3 srgb_to_linear(const glm::dvec3& encoded);

/// `points` (any range, e.g. ParaView's RGBPoints) stretched from their
/// first and last value onto [lo, hi], as ParaView applies a preset to data,
/// and decoded from sRGB to linear when `decode_srgb`. A single point
/// becomes a constant over [lo, hi].
std::vector<ColorPoint> stretch_colors(const std::vector<ColorPoint>& points, double lo, double hi, bool decode_srgb);

}  // namespace hexray

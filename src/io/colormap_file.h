#pragma once
// ParaView's JSON colour-map presets (what "Save as preset" and the preset
// manager write): a file holding an array of presets, or a single preset
// object, each with a "Name" and "RGBPoints" — a flat list x0, r0, g0, b0,
// x1, r1, ... of data values and colours in [0, 1]. Other keys (ColorSpace,
// NanColor, Points for opacity, ...) are ignored: opacity comes from the scene.

#include <filesystem>
#include <string_view>
#include <vector>

#include "composite/transfer_function.h"

namespace hexray {

/// The colour points of the preset called `preset_name`, or of the first
/// preset when the name is empty, in file order. Throws InputError naming the
/// file (and the line and column where one applies) for a missing or unreadable
/// file, malformed JSON, a preset that is not an object, no "RGBPoints", a
/// length that is not a positive multiple of 4, a non-number, a colour outside
/// [0, 1], decreasing values, or an unknown preset name (the message lists the
/// names present).
std::vector<ColorPoint> read_paraview_colormap(const std::filesystem::path& path,
                                               std::string_view preset_name = {});

}  // namespace hexray

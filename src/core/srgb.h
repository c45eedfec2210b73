#pragma once
// The sRGB transfer curve (IEC 61966-2-1): the one home of its constants,
// used where colours are published in sRGB (colour-map presets) and where
// 8-bit images are encoded for viewing (io/png_module).

#include <cmath>

namespace hexray {

/// Encoded sRGB value in [0, 1] to linear light.
inline double srgb_to_linear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

/// Linear light to the encoded sRGB value; values outside [0, 1] are encoded
/// as they come (callers clamp after encoding).
inline double linear_to_srgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace hexray

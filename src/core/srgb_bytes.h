#pragma once
// 8-bit sRGB codes of linear values without a pow per value. The code of a
// linear value v is round(255 · linear_to_srgb(clamp(v, 0, 1))), a step
// function of v: the 255 linear values where it steps up are found once, by
// bisection on that formula itself, so a code is a search among them and is
// the formula's for every input (it is monotone in v;
// tests/core/test_srgb_bytes.cpp checks every step's two sides and a dense
// sweep). PNG encoding spent more time in pow than in compression.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/srgb.h"

namespace hexray {

/// The formula: `linear` clamped to [0, 1], encoded, rounded to 8 bits.
inline std::uint8_t srgb_byte_by_formula(double linear) {
    const double encoded = std::clamp(linear_to_srgb(std::clamp(linear, 0.0, 1.0)), 0.0, 1.0);
    return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

class SrgbBytes {
public:
    /// The one table (built on first use, about 16,000 pow calls).
    static const SrgbBytes& table() {
        static const SrgbBytes built;
        return built;
    }

    /// srgb_byte_by_formula(linear) for every finite or infinite input; 0 for NaN.
    std::uint8_t encode(double linear) const {
        int code = 0;  // the largest code whose step lies at or below `linear`
        for (int stride = 128; stride > 0; stride >>= 1)
            if (step_[static_cast<std::size_t>(code + stride)] <= linear) code += stride;
        return static_cast<std::uint8_t>(code);
    }

    /// The smallest double whose code is `code` (1 ... 255).
    double step(int code) const { return step_[static_cast<std::size_t>(code)]; }

private:
    SrgbBytes() {
        step_[0] = -std::numeric_limits<double>::infinity();
        for (int code = 1; code <= 255; ++code) {
            double below = std::max(step_[static_cast<std::size_t>(code - 1)], 0.0);  // step_[0] is −∞
            double at = 1.0;  // srgb_byte_by_formula(below) < code <= srgb_byte_by_formula(at)
            while (std::nextafter(below, at) < at) {
                const double middle = below + 0.5 * (at - below);
                (srgb_byte_by_formula(middle) >= code ? at : below) = middle;
            }
            step_[static_cast<std::size_t>(code)] = at;
        }
    }

    std::array<double, 256> step_{};
};

}  // namespace hexray

#pragma once
// One frame: prepare every renderable for the camera, then run the scanlines
// in bands on oneTBB's threads. Bands have a fixed height, every traced pixel
// is computed on its own, and an interpolated one only from its own band's
// traced pixels (scanline/adaptive_refinement.h), so the image is
// bit-identical for any thread count.

#include <cstdint>
#include <functional>

#include "core/image.h"
#include "scanline/scene.h"

namespace hexray {

struct FrameStats {
    double prepare_ms = 0.0;     // projecting and filing the elements
    double render_ms = 0.0;      // the scanline loop
    std::uint64_t pixels_traced = 0;  // the rest interpolated (RenderSettings::adaptive_tolerance)
    std::uint64_t rays = 0;
    std::uint64_t element_tests = 0;  // ray–element intersection tests
    std::uint64_t volume_spans = 0;   // spans volumes put on the rays (a curvilinear volume's: cells crossed)
    // Samples whose colour or alpha came out NaN or infinite (a bug or data
    // no reader caught); each is replaced by nothing (the background, fully
    // transparent), so no image ever holds a NaN pixel.
    std::uint64_t nonfinite_samples = 0;
    // Objects with at least one element whose footprint reaches the screen
    // (the rest are wholly behind the eye or outside the view).
    std::uint64_t objects_in_view = 0;
};

/// Called after each band with the rows finished so far; from any thread, one
/// call at a time.
using ProgressCallback = std::function<void(int rows_done, int rows_total)>;

/// The ray's shared sample positions: `[render] step`, or else the smallest
/// step any object asks for (t0 = 0, the ray's origin), times `[render]
/// step_scale`, which scales the cells' own steps too.
SamplePositions sample_positions(const Scene& scene);

/// Renders `scene` at its image size: premultiplied RGB and the opacity the
/// rays gathered from the objects alone, without the background, so partial
/// frames composite by depth; add_background (core/image.h) gives the
/// picture seen over `scene.image.background`.
Image render_frame(Scene& scene, FrameStats* stats = nullptr, const ProgressCallback& progress = {});

}  // namespace hexray

#pragma once
// The pixels an element may cover on the screen this frame: an inclusive
// rectangle of columns and rows. It is conservative — it may name pixels the
// element misses, never the reverse — because it only decides which elements
// a ray tests, never whether it hits.
//
// An element is bounded by the convex hull of its points. Rays only reach
// depths past the eye plane (a perspective camera's rays leave the eye, an
// orthographic one's leave the plane through it), so a hull wholly at or
// behind that plane gets no footprint, and one straddling it is clipped
// there: its footprint bounds the projection of the part in front. For a
// perspective camera that part reaches the eye plane, where points project
// to infinity in the direction they lie off the eye, so the footprint runs
// to the screen's edge on those sides; only an element around (or next to)
// the eye covers the whole screen.

#include <array>
#include <cstddef>

#include "core/camera.h"

namespace hexray {

struct ScreenFootprint {
    int column_min = 0, column_max = -1;
    int row_min = 0, row_max = -1;

    bool empty() const { return row_min > row_max || column_min > column_max; }
    bool covers(int column, int row) const {
        return column >= column_min && column <= column_max && row >= row_min && row <= row_max;
    }
};

/// A point as footprints need it, made once per vertex a frame: where it lies
/// in the camera's frame and, where it has one, on the screen.
struct FootprintPoint {
    ViewPoint view;
    ScreenPoint screen;  // meaningful for depth > 0 (perspective) or any depth (orthographic)
};

FootprintPoint footprint_point(const Camera& camera, const glm::dvec3& p);

/// The footprint of the convex hull of up to kMaxPoints points.
class FootprintBuilder {
public:
    static constexpr std::size_t kMaxPoints = 8;

    explicit FootprintBuilder(const Camera& camera) : camera_(&camera) {}
    void add(const FootprintPoint& p);
    ScreenFootprint finish() const;

private:
    ScreenFootprint clipped() const;

    const Camera* camera_;
    std::array<FootprintPoint, kMaxPoints> points_{};
    std::size_t count_ = 0;
};

}  // namespace hexray

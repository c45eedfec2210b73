#include "primitives/screen_footprint.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace hexray {
namespace {

// Projection and ray generation round differently; a thousandth of a pixel
// keeps an element whose edge lies on a pixel boundary in both pixels.
constexpr double kMarginPixels = 1e-3;

// A lateral offset from the eye this small, relative to the element's own
// offsets, may have its sign wrong by rounding: both sides are kept.
constexpr double kLateralTolerance = 1e-9;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// [lo, hi] in continuous coordinates to inclusive cells of [0, count); false when none.
bool cell_range(double lo, double hi, int count, int& first, int& last) {
    lo -= kMarginPixels;
    hi += kMarginPixels;
    if (!(hi >= 0.0) || !(lo < count)) return false;  // also rejects NaN
    first = static_cast<int>(std::floor(std::max(lo, 0.0)));
    last = static_cast<int>(std::floor(std::min(hi, static_cast<double>(count) - 0.5)));
    return first <= last;
}

struct ScreenBox {
    double x_min = kInfinity, x_max = -kInfinity, y_min = kInfinity, y_max = -kInfinity;

    void add(const ScreenPoint& p) {
        x_min = std::min(x_min, p.x);
        x_max = std::max(x_max, p.x);
        y_min = std::min(y_min, p.y);
        y_max = std::max(y_max, p.y);
    }
    ScreenFootprint footprint(int width, int height) const {
        ScreenFootprint f;
        if (!cell_range(x_min, x_max, width, f.column_min, f.column_max) ||
            !cell_range(y_min, y_max, height, f.row_min, f.row_max))
            return ScreenFootprint{};
        return f;
    }
};

ScreenFootprint whole_screen(int width, int height) { return {0, width - 1, 0, height - 1}; }

bool finite(const ViewPoint& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.depth); }

}  // namespace

FootprintPoint footprint_point(const Camera& camera, const glm::dvec3& p) {
    FootprintPoint f;
    f.view = camera.to_view(p);
    if (!camera.perspective() || f.view.depth > 0.0) f.screen = camera.to_screen(f.view);
    return f;
}

void FootprintBuilder::add(const FootprintPoint& p) {
    assert(count_ < kMaxPoints);
    points_[count_++] = p;
}

ScreenFootprint FootprintBuilder::finish() const {
    const int width = camera_->width(), height = camera_->height();
    if (count_ == 0) return {};
    std::size_t in_front = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        if (!finite(points_[i].view)) return whole_screen(width, height);  // no bound to trust
        if (points_[i].view.depth > 0.0) ++in_front;
    }
    if (in_front == 0) return {};  // wholly at or behind the eye plane: no ray reaches it
    if (in_front < count_) return clipped();
    ScreenBox box;
    for (std::size_t i = 0; i < count_; ++i) box.add(points_[i].screen);
    if (!std::isfinite(box.x_min + box.x_max + box.y_min + box.y_max)) return whole_screen(width, height);
    return box.footprint(width, height);
}

// The hull cut by the eye plane: its vertices there are the points in front
// and the crossings of the segments between a point in front and one behind
// (every hull edge that crosses is such a segment).
ScreenFootprint FootprintBuilder::clipped() const {
    const int width = camera_->width(), height = camera_->height();
    double lateral = 0.0;  // the scale of the element's offsets from the eye
    for (std::size_t i = 0; i < count_; ++i)
        lateral = std::max({lateral, std::abs(points_[i].view.x), std::abs(points_[i].view.y)});
    const double tolerance = kLateralTolerance * lateral;
    ScreenBox box;
    for (std::size_t i = 0; i < count_; ++i)
        if (points_[i].view.depth > 0.0) box.add(points_[i].screen);
    for (std::size_t i = 0; i < count_; ++i)
        for (std::size_t j = 0; j < count_; ++j) {
            const ViewPoint &a = points_[i].view, &b = points_[j].view;
            if (!(a.depth > 0.0) || b.depth > 0.0) continue;
            const double s = a.depth / (a.depth - b.depth);
            const ViewPoint crossing{a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s, 0.0};
            if (!camera_->perspective()) {
                box.add(camera_->to_screen(crossing));
                continue;
            }
            // On the eye plane: a point at infinity, off the eye's screen
            // position in the direction of its offset (screen y runs down).
            if (crossing.x >= -tolerance) box.x_max = kInfinity;
            if (crossing.x <= tolerance) box.x_min = -kInfinity;
            if (crossing.y >= -tolerance) box.y_min = -kInfinity;
            if (crossing.y <= tolerance) box.y_max = kInfinity;
        }
    return box.footprint(width, height);
}

}  // namespace hexray

#include "primitives/screen_footprint.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

// Projection and ray generation round differently; a thousandth of a pixel
// keeps an element whose edge lies on a pixel boundary in both pixels.
constexpr double kMarginPixels = 1e-3;

// [lo, hi] in continuous coordinates to inclusive cells of [0, count); false when none.
bool cell_range(double lo, double hi, int count, int& first, int& last) {
    lo -= kMarginPixels;
    hi += kMarginPixels;
    if (!(hi >= 0.0) || !(lo < count)) return false;  // also rejects NaN
    first = static_cast<int>(std::floor(std::max(lo, 0.0)));
    last = static_cast<int>(std::floor(std::min(hi, static_cast<double>(count) - 0.5)));
    return first <= last;
}

}  // namespace

void FootprintBuilder::add(const std::optional<ScreenPoint>& p) {
    if (!p || !std::isfinite(p->x) || !std::isfinite(p->y)) {
        unbounded_ = true;
        return;
    }
    if (!any_) {
        x_min_ = x_max_ = p->x;
        y_min_ = y_max_ = p->y;
        any_ = true;
        return;
    }
    x_min_ = std::min(x_min_, p->x);
    x_max_ = std::max(x_max_, p->x);
    y_min_ = std::min(y_min_, p->y);
    y_max_ = std::max(y_max_, p->y);
}

ScreenFootprint FootprintBuilder::finish(int width, int height) const {
    ScreenFootprint f;
    if (unbounded_) {
        f.column_max = width - 1;
        f.row_max = height - 1;
        return f;
    }
    if (!any_) return f;
    if (!cell_range(x_min_, x_max_, width, f.column_min, f.column_max) ||
        !cell_range(y_min_, y_max_, height, f.row_min, f.row_max))
        return ScreenFootprint{};
    return f;
}

}  // namespace hexray

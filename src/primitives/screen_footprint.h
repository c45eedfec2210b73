#pragma once
// The pixels an element may cover on the screen this frame: an inclusive
// rectangle of columns and rows. It is conservative — it may name pixels the
// element misses, never the reverse — because it only decides which elements
// a ray tests, never whether it hits.

#include <optional>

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

/// Grows the screen rectangle of a set of projected points. A point with no
/// projection (behind a perspective eye) makes the footprint the whole screen.
class FootprintBuilder {
public:
    void add(const std::optional<ScreenPoint>& p);
    ScreenFootprint finish(int width, int height) const;

private:
    bool any_ = false;
    bool unbounded_ = false;
    double x_min_ = 0.0, x_max_ = 0.0, y_min_ = 0.0, y_max_ = 0.0;
};

}  // namespace hexray

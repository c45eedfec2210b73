#include "scanline/adaptive_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexray {
namespace {

// Block corners along one axis: first, first + kBlock, ..., and last.
std::vector<int> corner_positions(int first, int last) {
    std::vector<int> positions;
    for (int p = first; p < last; p += AdaptiveRefinement::kBlock) positions.push_back(p);
    positions.push_back(last);
    return positions;
}

// Where p lies between a and b, 0 where they coincide.
float fraction(int p, int a, int b) { return b > a ? static_cast<float>(p - a) / static_cast<float>(b - a) : 0.0f; }

// a + (b − a)·f: exactly a where a = b, so a uniform block stays uniform.
glm::vec4 lerp(const glm::vec4& a, const glm::vec4& b, float f) { return a + (b - a) * f; }

float largest_difference(const glm::vec4& a, const glm::vec4& b) {
    const glm::vec4 d = glm::abs(a - b);
    if (std::isnan(d.x + d.y + d.z + d.w)) return std::numeric_limits<float>::infinity();
    return std::max(std::max(d.x, d.y), std::max(d.z, d.w));
}

}  // namespace

int AdaptiveRefinement::last_row(int row_begin, int row_end, int height) {
    return std::max(row_begin, std::min(row_end, height - 1));
}

std::vector<int> AdaptiveRefinement::corner_columns(int width) { return corner_positions(0, width - 1); }

std::vector<int> AdaptiveRefinement::band_edge_columns(int width) {
    const std::vector<int> corners = corner_columns(width);
    std::vector<int> columns;
    for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
        columns.push_back(corners[c]);
        if (corners[c + 1] - corners[c] > kFinestTested) columns.push_back((corners[c] + corners[c + 1]) / 2);
    }
    columns.push_back(corners.back());
    return columns;
}

std::size_t AdaptiveRefinement::index(int column, int row) const {
    return static_cast<std::size_t>(row - row_begin_) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(column);
}

glm::vec4 AdaptiveRefinement::traced(int column, int row) {
    const std::size_t i = index(column, row);
    if (!is_traced_[i]) {
        (*pixels_)[i] = (*trace_)(column, row);
        is_traced_[i] = 1;
        ++traced_count_;
    }
    return (*pixels_)[i];
}

std::uint64_t AdaptiveRefinement::refine_band(int width, int row_begin, int row_end, int height, const Trace& trace,
                                              const std::vector<std::uint8_t>& traced_only,
                                              std::vector<glm::vec4>& pixels) {
    const int last = last_row(row_begin, row_end, height);
    width_ = width;
    row_begin_ = row_begin;
    row_end_ = row_end;
    trace_ = &trace;
    pixels_ = &pixels;
    traced_only_ = &traced_only;
    traced_count_ = 0;
    const std::size_t size = static_cast<std::size_t>(width) * static_cast<std::size_t>(last - row_begin + 1);
    pixels.assign(size, glm::vec4(0.0f));
    is_traced_.assign(size, 0);
    if (width <= 0) return 0;
    if (!(tolerance_ > 0.0f)) {  // every pixel traced
        for (int row = row_begin; row < row_end; ++row)
            for (int column = 0; column < width; ++column) traced(column, row);
        return traced_count_;
    }
    const std::vector<int> columns = corner_columns(width);
    const std::vector<int> rows = corner_positions(row_begin, last);
    for (int y : rows)
        for (int x : columns) traced(x, y);
    // Consecutive corners bound the blocks; a single one (a band one row
    // tall, an image one column wide) bounds a block of no extent.
    const std::size_t row_blocks = std::max<std::size_t>(rows.size() - 1, 1);
    const std::size_t column_blocks = std::max<std::size_t>(columns.size() - 1, 1);
    for (std::size_t r = 0; r < row_blocks; ++r)
        for (std::size_t c = 0; c < column_blocks; ++c)
            refine(columns[c], rows[r], columns[std::min(c + 1, columns.size() - 1)],
                   rows[std::min(r + 1, rows.size() - 1)]);
    return traced_count_;
}

// The block's 4 corners are traced; x0 ≤ x1, y0 ≤ y1.
void AdaptiveRefinement::refine(int x0, int y0, int x1, int y1) {
    if (x1 - x0 <= 1 && y1 - y0 <= 1) return;  // every pixel is a corner
    if (holds_traced_only(x0, y0, x1, y1)) {
        trace_all(x0, y0, x1, y1);
        return;
    }
    const int xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
    if (blends_within_tolerance(x0, y0, x1, y1, xm, ym)) {
        fill(x0, y0, x1, y1);
        return;
    }
    // Quarters (halves where the block is one pixel across), corners first.
    const int xs[3] = {x0, xm, x1}, ys[3] = {y0, ym, y1};
    const int x_parts = x1 - x0 >= 2 ? 2 : 1, y_parts = y1 - y0 >= 2 ? 2 : 1;
    const auto x_at = [&](int i) { return x_parts == 2 ? xs[i] : (i == 0 ? x0 : x1); };
    const auto y_at = [&](int j) { return y_parts == 2 ? ys[j] : (j == 0 ? y0 : y1); };
    for (int j = 0; j < y_parts; ++j)
        for (int i = 0; i < x_parts; ++i) {
            const int a = x_at(i), b = x_at(i + 1), c = y_at(j), d = y_at(j + 1);
            traced(a, c);
            traced(b, c);
            traced(a, d);
            traced(b, d);
            refine(a, c, b, d);
        }
}

glm::vec4 AdaptiveRefinement::blend(int x0, int y0, int x1, int y1, int x, int y) {
    const float fx = fraction(x, x0, x1);
    return lerp(lerp(traced(x0, y0), traced(x1, y0), fx), lerp(traced(x0, y1), traced(x1, y1), fx),
                fraction(y, y0, y1));
}

// The centre is traced and compared with the corners' blend; a block larger
// than kFinestTested is checked at its edge midpoints too, so that the
// points tested are never further apart than in the smallest blocks.
bool AdaptiveRefinement::blends_within_tolerance(int x0, int y0, int x1, int y1, int xm, int ym) {
    const auto fits = [&](int x, int y) {
        return largest_difference(traced(x, y), blend(x0, y0, x1, y1, x, y)) <= tolerance_;
    };
    if (!fits(xm, ym)) return false;
    if (x1 - x0 <= kFinestTested && y1 - y0 <= kFinestTested) return true;
    return fits(xm, y0) && fits(xm, y1) && fits(x0, ym) && fits(x1, ym);
}

bool AdaptiveRefinement::holds_traced_only(int x0, int y0, int x1, int y1) const {
    if (traced_only_->empty()) return false;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if ((*traced_only_)[index(x, y)]) return true;
    return false;
}

// Not the next band's row, which this band only needs at block corners.
void AdaptiveRefinement::trace_all(int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= std::min(y1, row_end_ - 1); ++y)
        for (int x = x0; x <= x1; ++x) traced(x, y);
}

// The block's untraced pixels take its corners' bilinear blend; on an edge
// the blend depends only on that edge's two corners, so the blocks either
// side of it agree.
// The corners are read once for the block, not once per pixel; each pixel
// takes blend's expression, so the same value.
void AdaptiveRefinement::fill(int x0, int y0, int x1, int y1) {
    const glm::vec4 c00 = traced(x0, y0), c10 = traced(x1, y0), c01 = traced(x0, y1), c11 = traced(x1, y1);
    for (int y = y0; y <= y1; ++y) {
        const float fy = fraction(y, y0, y1);
        for (int x = x0; x <= x1; ++x) {
            const std::size_t i = index(x, y);
            if (is_traced_[i]) continue;
            const float fx = fraction(x, x0, x1);
            (*pixels_)[i] = lerp(lerp(c00, c10, fx), lerp(c01, c11, fx), fy);
        }
    }
}

}  // namespace hexray

#include "grid/cell_bins.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

struct Box {
    glm::dvec3 lo, hi;
};

Box widened_box(const BlockCells& cells, std::uint32_t cell) {
    const CellCorners c = cells.corners(cell);
    Box b{c[0], c[0]};
    for (const auto& p : c) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    const double margin = kCellBoxMargin * cells.size(cell);
    return {b.lo - margin, b.hi + margin};
}

}  // namespace

std::array<std::size_t, 3> CellBins::bin_of(const glm::dvec3& p) const {
    std::array<std::size_t, 3> b{};
    for (glm::length_t a = 0; a < 3; ++a) {
        const double f = std::floor((p[a] - lo_[a]) * bins_per_unit_[a]);
        const auto last = static_cast<double>(n_[static_cast<std::size_t>(a)] - 1);
        b[static_cast<std::size_t>(a)] = static_cast<std::size_t>(std::clamp(f, 0.0, last));
    }
    return b;
}

CellBins::CellBins(const BlockCells& cells) {
    if (cells.usable_cell_count() == 0) return;
    const double margin = kCellBoxMargin * glm::length(cells.bounds_max() - cells.bounds_min());
    lo_ = cells.bounds_min() - margin;
    hi_ = cells.bounds_max() + margin;
    // About one bin per cell, the bins as near cubes as the bounds allow.
    const glm::dvec3 extent = glm::max(hi_ - lo_, glm::dvec3(1e-300));
    const double volume = extent.x * extent.y * extent.z;
    const double per_unit = std::cbrt(static_cast<double>(cells.usable_cell_count()) / volume);
    for (glm::length_t a = 0; a < 3; ++a) {
        const double n = std::clamp(std::round(extent[a] * per_unit), 1.0, 1024.0);
        n_[static_cast<std::size_t>(a)] = static_cast<std::size_t>(n);
        bins_per_unit_[a] = n / extent[a];
    }
    const std::size_t bins = n_[0] * n_[1] * n_[2];
    // Two passes over the cells: count each bin's cells, then file them, in
    // ascending cell order within every bin.
    std::vector<std::uint32_t> count(bins + 1, 0);
    const auto for_each_bin = [&](std::uint32_t cell, auto&& visit) {
        const Box box = widened_box(cells, cell);
        const auto lo = bin_of(box.lo), hi = bin_of(box.hi);
        for (std::size_t k = lo[2]; k <= hi[2]; ++k)
            for (std::size_t j = lo[1]; j <= hi[1]; ++j)
                for (std::size_t i = lo[0]; i <= hi[0]; ++i) visit(i + n_[0] * (j + n_[1] * k));
    };
    const auto cell_count = static_cast<std::uint32_t>(cells.cell_count());
    for (std::uint32_t c = 0; c < cell_count; ++c)
        if (cells.usable(c)) for_each_bin(c, [&](std::size_t b) { ++count[b + 1]; });
    for (std::size_t b = 0; b < bins; ++b) count[b + 1] += count[b];
    start_ = count;
    cells_.resize(start_.back());
    for (std::uint32_t c = 0; c < cell_count; ++c)
        if (cells.usable(c)) for_each_bin(c, [&](std::size_t b) { cells_[count[b]++] = c; });
}

std::span<const std::uint32_t> CellBins::candidates(const glm::dvec3& p) const {
    if (start_.empty() || !std::isfinite(p.x + p.y + p.z) || glm::any(glm::lessThan(p, lo_)) || glm::any(glm::greaterThan(p, hi_))) return {};
    const auto b = bin_of(p);
    const std::size_t bin = b[0] + n_[0] * (b[1] + n_[1] * b[2]);
    return {cells_.data() + start_[bin], cells_.data() + start_[bin + 1]};
}

}  // namespace hexray
